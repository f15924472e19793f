"""
Reflection
==========

Slide "Reflection": the slide builds it with Scale(-1, 0, 0), which has determinant 0 and
flattens y and z (erratum E3). A reflection about the plane x = 0 is Scale(-1, 1, 1).
"""
# needs: Matrix4x4

import matplotlib.pyplot as plt
import numpy as np

import armillary as am

p = am.Vector3(1, 2, 3)
for slide, right in [((-1, 0, 0), (-1, 1, 1)), ((0, -1, 0), (1, -1, 1)), ((0, 0, -1), (1, 1, -1))]:
    bad, good = am.Matrix4x4.scale(am.Vector3(*slide)), am.Matrix4x4.scale(am.Vector3(*right))
    print(f"slide Scale{slide}: det {bad.determinant:+.0f}, (1,2,3) -> {bad.multiply_point(p)}")
    print(f"      Scale{right}: det {good.determinant:+.0f}, (1,2,3) -> {good.multiply_point(p)}")
print(
    "Matrix4x4.reflection(right) == Scale(-1,1,1):",
    am.Matrix4x4.reflection(am.Vector3.right) == am.Matrix4x4.scale(am.Vector3(-1, 1, 1)),
)
print(
    "over (0,0,0): Scale(-1,-1,-1) ->", am.Matrix4x4.scale(am.Vector3(-1, -1, -1)).multiply_point(p)
)

# %%
# An asymmetric shape (an "F" in the x-y plane) and its images. ``Scale(-1, 1, 1)`` mirrors
# it about the plane x = 0 (det -1: the handedness flips, the F reads backwards); the slide's
# ``Scale(-1, 0, 0)`` (det 0) flattens it onto the x axis.

f_shape = [(0.5, 0), (0.5, 2), (1.7, 2), (1.7, 1.6), (0.9, 1.6), (0.9, 1.2), (1.5, 1.2)]
f_shape += [(1.5, 0.8), (0.9, 0.8), (0.9, 0), (0.5, 0)]
fig, ax = plt.subplots(figsize=(6.4, 4.2), layout="constrained")
for matrix, label, colour in (
    (am.Matrix4x4.identity, "F", "0.45"),
    (am.Matrix4x4.scale(am.Vector3(-1, 1, 1)), "Scale(-1, 1, 1): det -1, a reflection", "tab:blue"),
    (am.Matrix4x4.scale(am.Vector3(-1, 0, 0)), "Scale(-1, 0, 0): det 0, flattened", "tab:red"),
):
    pts = np.array([matrix.multiply_point(am.Vector3(x, y, 0)) for x, y in f_shape])
    ax.fill(pts[:, 0], pts[:, 1], color=colour, alpha=0.3)
    ax.plot(pts[:, 0], pts[:, 1], color=colour, lw=2.5, label=label)
ax.axvline(0, color="k", lw=1, ls="--")
ax.text(0.05, 2.2, "mirror plane x = 0", fontsize=9)
ax.set(aspect="equal", xlabel="x", ylabel="y", ylim=(-0.4, 2.5), title="Reflection vs the slide")
ax.legend(loc="lower center", bbox_to_anchor=(0.5, 1.08), ncols=1, frameon=False, fontsize=9)
plt.show()
