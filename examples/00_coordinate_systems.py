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

import armillary as am
from armillary import plots

V = am.Vector3
print("right x up =", V.cross(V.right, V.up), "= forward (the cross product is one formula)")
q = am.Quaternion.euler(0, 90, 0)
print("Euler(0, 90, 0) * right =", q * V.right, "  slide: clockwise about +y in Unity")
print("the same point in a right-handed frame:", am.mirror_point((1, 2, 3)))
print("the same rotation in a right-handed frame:", am.mirror_quat(q))

# %%
# The two frames, drawn as a viewer sees them (``armillary.plots.handedness_figure``).
# matplotlib's axes are right-handed, so Unity's (x, y, z) is drawn on matplotlib's
# (x, z, y) axes (a swap: the picture stays left-handed), the right-handed frame's
# (x, y, z) on (x, -z, y). The arc is the path of +X under a rotation about +Y from 0 to
# 90 degrees, the same numbers in both frames.

plots.handedness_figure()
plt.show()
