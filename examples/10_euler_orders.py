"""
Euler angles: the 12 sequences
==============================

Slides "Euler Angles" (the 12 axis orders), "Euler Angle Order" and "Vehicle Orientation":
Unity's Euler(x, y, z) is extrinsic "zxy" with (z, x, y) = intrinsic "YXZ" with (y, x, z).
"""
# needs: conversions

import matplotlib.pyplot as plt

import armillary as am
from armillary import plots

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


def draw_gimbal(ax, seq, angles):
    plots.draw_gimbal(ax, seq, angles)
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
