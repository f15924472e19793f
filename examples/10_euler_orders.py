"""
Euler angles: the 12 sequences
==============================

Slides "Euler Angles" (the 12 axis orders), "Euler Angle Order" and "Vehicle Orientation":
Unity's Euler(x, y, z) is extrinsic "zxy" with (z, x, y) = intrinsic "YXZ" with (y, x, z).
"""
# needs: conversions

import matplotlib.pyplot as plt
import numpy as np

import armillary as am

angles = (30, 60, 45)
unity = am.Quaternion.euler(*angles)
print("Quaternion.euler(30, 60, 45)       =", unity)
print(
    "euler_to_quat((45, 30, 60), 'zxy') =",
    am.conversions.euler_to_quat((45, 30, 60), "zxy", degrees=True),
)
print(
    "euler_to_quat((60, 30, 45), 'YXZ') =",
    am.conversions.euler_to_quat((60, 30, 45), "YXZ", degrees=True),
)
for seq in "XYZ XZY XYX XZX YXZ YZX YXY YZY ZXY ZYX ZXZ ZYZ".split():
    q = am.conversions.euler_to_quat(angles, seq, degrees=True)
    same = q.angle(am.conversions.euler_to_quat(angles[::-1], seq[::-1].lower(), degrees=True))
    print(f"{seq}: {q}  (= extrinsic {seq[::-1].lower()} reversed: {same:.1e} deg apart)")

# %%
# The gimbal of each intrinsic sequence at the same angles (30, 60, 45). A sequence ABC is
# three nested rings: the outer ring turns about A, the middle one (carried by it) about B,
# the inner one (carried by both) about C; the black arrow is the object's forward axis.
# The Tait-Bryan sequences use three different axes, the proper Euler ones (XYX, ...)
# use their first axis twice. Unity's ``Euler(x, y, z)`` is the gimbal YXZ.
# Unity's (x, y, z) is drawn on matplotlib's (x, z, y) axes, so the picture is Unity's.

colours = ("#dc3232", "#28aa3c", "#285ae6")
styles = ("-", (0, (1.2, 1.2)), (0, (5, 2)))


def to_mpl(p):
    return np.asarray(p, dtype=float)[..., [0, 2, 1]]


def ring(axis, radius, n=80):
    """A circle of the given radius about the unit axis ``axis`` (0, 1, 2), as (n, 3)."""
    u, w = np.eye(3)[(axis + 1) % 3], np.eye(3)[(axis + 2) % 3]
    t = np.linspace(0, 2 * np.pi, n)
    return radius * (np.outer(np.cos(t), u) + np.outer(np.sin(t), w))


def draw_gimbal(ax, seq, angles):
    rotation = am.Quaternion.identity
    for i, (letter, angle) in enumerate(zip(seq, angles)):
        axis = "XYZ".index(letter)
        rotation = rotation * am.conversions.axis_angle_to_quat(
            np.eye(3)[axis], angle, degrees=True
        )
        m = am.conversions.quat_to_matrix(rotation)
        r = to_mpl(ring(axis, (1.0, 0.82, 0.64)[i]) @ m.T)
        ax.plot(r[:, 0], r[:, 1], r[:, 2], color=colours[axis], ls=styles[i], lw=2)
    forward = to_mpl(np.asarray(rotation * am.Vector3.forward))
    ax.quiver(0, 0, 0, *forward, color="k", lw=1.5, arrow_length_ratio=0.2)
    ax.set(xlim=(-1, 1), ylim=(-1, 1), zlim=(-1, 1), xticks=[], yticks=[], zticks=[])
    ax.set_box_aspect((1, 1, 1), zoom=1.1)
    ax.view_init(elev=20, azim=-60)
    ax.set_title(seq + (" (Unity)" if seq == "YXZ" else ""), fontsize=11, pad=0)


sequences = "XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ".split()
fig = plt.figure(figsize=(10, 7.8), layout="constrained")
for i, seq in enumerate(sequences):
    draw_gimbal(fig.add_subplot(3, 4, i + 1, projection="3d"), seq, angles)
fig.suptitle(
    "The 12 intrinsic sequences at (30°, 60°, 45°): rings about x (red), y (green), z (blue);"
    "\nouter ring solid, middle dotted, inner dashed",
    fontsize=11,
)
plt.show()
