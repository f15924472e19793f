"""
Unity's Quaternion API
======================

Slides "Unity Quaternion": Dot, Euler, AngleAxis (the slide writes AxisAngle: erratum E16),
LookRotation, FromToRotation, Slerp, Lerp.
"""

import matplotlib.pyplot as plt
import numpy as np

import armillary as am

Q, V = am.Quaternion, am.Vector3
print("Dot(identity, Euler(0,90,0))  =", Q.dot(Q.identity, Q.euler(0, 90, 0)))
print("Euler(30, 60, 45)             =", Q.euler(30, 60, 45))
print("AngleAxis(90, up)             =", Q.angle_axis(90, V.up))
print("LookRotation(right)           =", Q.look_rotation(V.right))
print("FromToRotation(up, forward)   =", Q.from_to_rotation(V.up, V.forward))
print("Slerp(identity, Ry90, 0.25)   =", Q.slerp(Q.identity, Q.euler(0, 90, 0), 0.25))
print("Lerp(identity, Ry90, 0.25)    =", Q.lerp(Q.identity, Q.euler(0, 90, 0), 0.25))

# %%
# Two of them, drawn: ``FromToRotation(up, forward)`` turns +Y onto +Z (about +X);
# ``LookRotation(right)`` turns the frame so that its forward (+Z, blue) looks along +X,
# keeping up (+Y, green) up. Faint: the world axes; solid: the rotated frame.
# Unity's (x, y, z) is drawn on matplotlib's (x, z, y) axes.


def to_mpl(p):
    return np.asarray(p, dtype=float)[..., [0, 2, 1]]


colours = ("#dc3232", "#28aa3c", "#285ae6")
fig = plt.figure(figsize=(9, 4.4), layout="constrained")
for n, (title, q) in enumerate(
    (
        ("FromToRotation(up, forward)", Q.from_to_rotation(V.up, V.forward)),
        ("LookRotation(right)", Q.look_rotation(V.right)),
    )
):
    ax = fig.add_subplot(1, 2, n + 1, projection="3d")
    for k, axis in enumerate((V.right, V.up, V.forward)):
        ax.quiver(0, 0, 0, *to_mpl(axis), color=colours[k], alpha=0.2, lw=1.5)
        turned = to_mpl(q * axis)
        ax.quiver(0, 0, 0, *turned, color=colours[k], lw=2.5, arrow_length_ratio=0.12)
        ax.text(*(turned * 1.15), "xyz"[k] + "'", color=colours[k], fontweight="bold")
    ax.set(xlim=(-1, 1), ylim=(-1, 1), zlim=(-1, 1), xticks=[], yticks=[], zticks=[])
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=22, azim=-55)
    ax.set_title(title)
plt.show()
