"""
Quaternion conversions
======================

Slides "Quaternions as Rotations", "Quaternion to Matrix", "Quaternion to Axis/Angle",
"Matrix to Quaternion" (the slide's indices are transposed, z has a typo: erratum E9).
"""
# needs: quat_to_matrix

import math

import matplotlib.pyplot as plt
import numpy as np

import armillary as am

q = am.Quaternion.angle_axis(120, am.Vector3(1, 1, 1))
print("angle_axis(120, (1,1,1)) =", q, "  slide: (a sin 60, cos 60)")
angle, axis = q.to_angle_axis()
print("to_angle_axis            =", angle, axis, "  slide: 2 acos(w), v / sin(acos(w))")
m = np.asarray(am.quat_to_matrix(am.Quaternion.euler(30, 60, 45)))
print("quat_to_matrix(Euler(30,60,45)) =\n", m.round(4))
print("matrix_to_quat back =", am.matrix_to_quat(m))
w = math.sqrt(1 + np.trace(m)) / 2
x, y, z = (
    (m[1, 2] - m[2, 1]) / (4 * w),
    (m[2, 0] - m[0, 2]) / (4 * w),
    (m[0, 1] - m[1, 2]) / (4 * w),
)
print(f"slide's formula     = ({x:.4f}, {y:.4f}, {z:.4f}, {w:.4f})  (wrong)")

# %%
# The rotation by 120 degrees about (1, 1, 1) above, drawn: it carries x to y, y to z and
# z to x (the columns of its matrix), each along a cone about the axis.
# Unity's (x, y, z) is drawn on matplotlib's (x, z, y) axes.


def to_mpl(p):
    return np.asarray(p, dtype=float)[..., [0, 2, 1]]


colours = ("#dc3232", "#28aa3c", "#285ae6")
fig = plt.figure(figsize=(6, 5.6), layout="constrained")
ax = fig.add_subplot(projection="3d")
axis = np.ones(3) / math.sqrt(3)
ax.quiver(0, 0, 0, *to_mpl(axis * 1.4), color="k", lw=2.5, arrow_length_ratio=0.1)
ax.text(*to_mpl(axis * 1.5), "axis (1, 1, 1)", fontsize=10)
for n in range(3):
    e = np.eye(3)[n]
    ax.quiver(0, 0, 0, *to_mpl(e), color=colours[n], lw=2.2, arrow_length_ratio=0.1)
    ax.text(*to_mpl(e * 1.12), "xyz"[n], color=colours[n], fontsize=12, fontweight="bold")
    path = np.array(
        [
            np.asarray(am.Quaternion.angle_axis(a, am.Vector3(1, 1, 1)) * am.Vector3(*e))
            for a in range(0, 121, 4)
        ]
    )
    ax.plot(*to_mpl(path).T, color=colours[n], lw=1.2, ls="--")
ax.set(xlim=(-0.2, 1.2), ylim=(-0.2, 1.2), zlim=(-0.2, 1.2), xticks=[], yticks=[], zticks=[])
ax.set_box_aspect((1, 1, 1))
ax.view_init(elev=20, azim=-40)
ax.set_title("angle_axis(120, (1, 1, 1)): x → y → z → x")
plt.show()
