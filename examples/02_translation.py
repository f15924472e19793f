"""
Translation and its inverse
===========================

Slide "Translation": T = Matrix4x4.Translate((dx, dy, dz)), T^-1 negates the column.
"""
# needs: Matrix4x4

import matplotlib.pyplot as plt
import numpy as np

import armillary as am

t = am.Matrix4x4.translate(am.Vector3(1, 2, 3))
print("T =\n", np.asarray(t))
print("T.get_position()         =", t.get_position(), "  slide: (matrix[0,3], [1,3], [2,3])")
print("T.inverse.get_position() =", t.inverse.get_position(), "  slide: (-dx, -dy, -dz)")
print("T * T^-1 is identity:", (t * t.inverse).is_identity)

# %%
# The unit square moved by T = translate(1, 2, 3) and back by T^-1, seen from the front
# (x, y): the inverse undoes the move, ``T * T^-1`` is the identity.

square = [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5), (-0.5, -0.5)]
fig, ax = plt.subplots(figsize=(6, 4.4), layout="constrained")
for matrix, label, colour in (
    (am.Matrix4x4.identity, "square", "0.5"),
    (t, "T · square", "tab:blue"),
    (t.inverse, "T⁻¹ · square", "tab:orange"),
):
    pts = np.array([matrix.multiply_point(am.Vector3(x, y, 0)) for x, y in square])
    ax.fill(pts[:, 0], pts[:, 1], color=colour, alpha=0.25)
    ax.plot(pts[:, 0], pts[:, 1], color=colour, lw=2, label=label)
ax.annotate("", (1, 2), (0, 0), arrowprops={"arrowstyle": "->", "color": "tab:blue"})
ax.annotate("", (-1, -2), (0, 0), arrowprops={"arrowstyle": "->", "color": "tab:orange"})
ax.set(aspect="equal", xlabel="x", ylabel="y", title="translate(1, 2, 3) and its inverse")
ax.grid(alpha=0.3)
ax.legend(loc="upper left")
plt.show()
