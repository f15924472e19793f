"""
Coordinate systems: left- and right-handed frames
=================================================

Slide "LHS (Unity) / RHS coordinate systems". Unity's frame is left-handed: +X right,
+Y up, +Z forward (into the screen). glTF, OpenGL and three.js are right-handed with +Y
up, so their +Z points out of the screen. The numbers of a rotation are the same in both;
only the picture differs: the same ``Euler(0, 90, 0)`` turns +X to (0, 0, -1), which is
*clockwise* seen from above in Unity's frame and counter-clockwise in the right-handed
one. Changing frames is one mirror (``mirror_point``, ``mirror_quat``, default axis z).
"""

import matplotlib.pyplot as plt
import numpy as np

import armillary as am

V = am.Vector3
print("right x up =", V.cross(V.right, V.up), "= forward (the cross product is one formula)")
q = am.Quaternion.euler(0, 90, 0)
print("Euler(0, 90, 0) * right =", q * V.right, "  slide: clockwise about +y in Unity")
print("the same point in a right-handed frame:", am.mirror_point((1, 2, 3)))
print("the same rotation in a right-handed frame:", am.mirror_quat(q))

# %%
# The two frames, drawn as a viewer sees them. matplotlib's axes are right-handed, so
# Unity's (x, y, z) is drawn on matplotlib's (x, z, y) axes (a swap: the picture stays
# left-handed), the right-handed frame's (x, y, z) on (x, -z, y). The arc is the path of
# +X under a rotation about +Y from 0 to 90 degrees, the same numbers in both frames.


def to_mpl_unity(p):
    return np.asarray(p, dtype=float)[..., [0, 2, 1]]


def to_mpl_rh(p):
    p = np.asarray(p, dtype=float)
    return np.stack([p[..., 0], -p[..., 2], p[..., 1]], axis=-1)


colours = ("#dc3232", "#28aa3c", "#285ae6")
arc = np.array([am.Quaternion.euler(0, a, 0) * V.right for a in np.linspace(0, 90, 46)])
fig = plt.figure(figsize=(9, 4.6), layout="constrained")
panels = (
    ("Unity: left-handed, +Z forward", to_mpl_unity, "clockwise seen from +Y"),
    ("glTF / OpenGL: right-handed, +Z toward you", to_mpl_rh, "counter-clockwise seen from +Y"),
)
for i, (title, to_mpl, sense) in enumerate(panels):
    ax = fig.add_subplot(1, 2, i + 1, projection="3d")
    for k, name in enumerate("XYZ"):
        tip = to_mpl(np.eye(3)[k] * 1.2)
        ax.quiver(0, 0, 0, *tip, color=colours[k], lw=2.5, arrow_length_ratio=0.12)
        ax.text(*(tip * 1.12), f"+{name}", color=colours[k], fontsize=12, fontweight="bold")
    a = to_mpl(arc * 0.8)
    ax.plot(a[:, 0], a[:, 1], a[:, 2], color="k", lw=2)
    ax.quiver(*a[-2], *(a[-1] - a[-2]) * 4, color="k", lw=2, arrow_length_ratio=1.0)
    ax.set(xlim=(-1.2, 1.2), ylim=(-1.2, 1.2), zlim=(-1.2, 1.2), xticks=[], yticks=[], zticks=[])
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=22, azim=-60)
    ax.set_title(f"{title}\n(x → (0, 0, −1): {sense})", fontsize=10)
plt.show()
