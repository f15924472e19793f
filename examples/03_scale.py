"""
Scale and its inverse
=====================

Slide "Scale": S = diag(sx, sy, sz, 1). The slide prints S^-1 = diag(1/sx, 1/sx, 1/sx, 1);
the right inverse is diag(1/sx, 1/sy, 1/sz, 1) (erratum E2 in docs/lecture.md).
"""
# needs: Matrix4x4

import matplotlib.pyplot as plt
import numpy as np

import armillary as am

s = am.Matrix4x4.scale(am.Vector3(2, 4, 5))
print("diag(S.inverse)        =", np.diag(np.asarray(s.inverse)))
slide = np.diag([1 / 2, 1 / 2, 1 / 2, 1])
print("diag(S @ slide's S^-1) =", np.diag(np.asarray(s) @ slide), " (not the identity)")

# %%
# The unit square scaled by S = diag(2, 4, 5), then by the right inverse (back to the
# square) and by the slide's "inverse" diag(1/2, 1/2, 1/2): it ends twice as tall as it
# started (seen from the front, x and y).

square = [(0, 0), (1, 0), (1, 1), (0, 1), (0, 0)]
slide_inverse = am.Matrix4x4.scale(am.Vector3(0.5, 0.5, 0.5))
fig, ax = plt.subplots(figsize=(6, 4.6), layout="constrained")
for matrix, label, colour in (
    (s, "S · square", "tab:blue"),
    (s.inverse * s, "S⁻¹ · S · square (the square)", "tab:green"),
    (slide_inverse * s, "slide's S⁻¹ · S · square", "tab:red"),
):
    pts = np.array([matrix.multiply_point(am.Vector3(x, y, 0)) for x, y in square])
    ax.fill(pts[:, 0], pts[:, 1], color=colour, alpha=0.2)
    ax.plot(pts[:, 0], pts[:, 1], color=colour, lw=2, label=label)
ax.set(aspect="equal", xlabel="x", ylabel="y", title="Scale and its inverse (erratum E2)")
ax.grid(alpha=0.3)
ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0))
plt.show()
