"""
Rotation about the x, y and z axes
==================================

Slides "Rotation in Z/X/Y-axis (Unity LHS CW)": Rz(45), Rx(30), Ry(60) via
``Matrix4x4.Rotate(Quaternion.Euler(...))``, and "Rotation in arbitrary axis":
``ra == ry * rx * rz``.
"""
# needs: Matrix4x4

import matplotlib.pyplot as plt
import numpy as np

import armillary as am

e, rot = am.Quaternion.euler, am.Matrix4x4.rotate
np.set_printoptions(precision=4, suppress=True)
for name, q in (("Rz(45)", e(0, 0, 45)), ("Rx(30)", e(30, 0, 0)), ("Ry(60)", e(0, 60, 0))):
    print(name, "=\n", np.asarray(rot(q)))
ra = rot(e(30, 60, 45))
rb = rot(e(0, 60, 0)) * rot(e(30, 0, 0)) * rot(e(0, 0, 45))
print("ra == rb (Z -> X -> Y):", ra == rb)
print("Rz(45)^-1 == Rz(-45):", rot(e(0, 0, 45)).inverse == rot(e(0, 0, -45)))

# %%
# Each rotation with its matrix. The faint arrows are the world axes, the solid ones the
# rotated axes (the matrix's columns); the arc shows where the next axis goes. In Unity's
# left-handed frame a positive angle is clockwise seen from the axis's positive end.
# Unity's (x, y, z) is drawn on matplotlib's (x, z, y) axes, so the picture is Unity's.


def to_mpl(p):
    return np.asarray(p, dtype=float)[..., [0, 2, 1]]


colours = ("#dc3232", "#28aa3c", "#285ae6")
rotations = (("Rx(30)", 0, (30, 0, 0)), ("Ry(60)", 1, (0, 60, 0)), ("Rz(45)", 2, (0, 0, 45)))
fig = plt.figure(figsize=(10, 4.8), layout="constrained")
for i, (name, axis, angles) in enumerate(rotations):
    m = np.asarray(rot(e(*angles)))[:3, :3]
    ax = fig.add_subplot(1, 3, i + 1, projection="3d")
    for k in range(3):
        w = to_mpl(np.eye(3)[k])
        ax.quiver(0, 0, 0, *w, color=colours[k], alpha=0.25, lw=1.5, arrow_length_ratio=0.1)
        r = to_mpl(m[:, k])
        ax.quiver(0, 0, 0, *r, color=colours[k], lw=2.5, arrow_length_ratio=0.12)
        ax.text(*(r * 1.15), "xyz"[k] + "'", color=colours[k], fontsize=11, fontweight="bold")
    moved = (axis + 1) % 3  # the axis that the rotation turns "next": y for x, z for y, x for z
    arc = np.array(
        [
            np.asarray(rot(e(*(np.asarray(angles) * t))))[:3, :3] @ np.eye(3)[moved] * 0.7
            for t in np.linspace(0, 1, 30)
        ]
    )
    a = to_mpl(arc)
    ax.plot(a[:, 0], a[:, 1], a[:, 2], color="k", lw=1.8)
    ax.set(xlim=(-1, 1), ylim=(-1, 1), zlim=(-1, 1), xticks=[], yticks=[], zticks=[])
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=18, azim=-50)
    rows = "\n".join("[" + "  ".join(f"{v:+.3f}" for v in row) + "]" for row in m)
    ax.set_title(f"{name} about {'xyz'[axis]}\n", fontsize=11)
    ax.text2D(0.5, -0.02, rows, transform=ax.transAxes, ha="center", va="top", family="monospace")
plt.show()
