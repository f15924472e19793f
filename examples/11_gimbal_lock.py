"""
Gimbal lock
===========

Slide "Gimbal Lock": rotate 30 about X, then 90 about Y; the current Z axis lines up with
X0, and rotating about Z turns the same degree of freedom as rotating about X.
"""
# needs: conversions

import matplotlib.pyplot as plt

import armillary as am
from armillary import plots

q = am.conversions.euler_to_quat((30, 90, 0), "XYZ", degrees=True)
print("current Z axis  =", q * am.Vector3.forward, "  slide: in line with X0")
lock = am.gimbal_lock(q, "XYZ")
print("gimbal_lock     =", lock.locked, f"(margin {lock.margin_degrees:.3g} deg)")
print(
    "XYZ(30,90,0) vs XYZ(20,90,10):",
    q.angle(am.conversions.euler_to_quat((20, 90, 10), "XYZ", degrees=True)),
    "deg",
)
print(
    "decoded back    =", am.conversions.quat_to_euler(q, "XYZ", degrees=True), "-", lock.assumption
)

# %%
# The XYZ gimbal free (middle angle 0) and locked (middle angle 90). The outer ring
# turns about x, the middle about y, the inner about z. At 90 degrees the inner ring's
# axis (blue arrow) lies along the outer ring's axis (red arrow): turning the inner
# ring does what turning the outer ring does, and one degree of freedom is gone.
# Unity's (x, y, z) is drawn on matplotlib's (x, z, y) axes.

fig = plt.figure(figsize=(9, 4.8), layout="constrained")
for i, middle in enumerate((0, 90)):
    ax = fig.add_subplot(1, 2, i + 1, projection="3d")
    plots.draw_gimbal(ax, "XYZ", (30, middle, 0), lw=2.5, forward=None, ring_axes=(1.45, 1.3, 1.15))
    q_here = am.conversions.euler_to_quat((30, middle, 0), "XYZ", degrees=True)
    state = am.gimbal_lock(q_here, "XYZ")
    ax.set(xlim=(-1, 1), ylim=(-1, 1), zlim=(-1, 1), xticks=[], yticks=[], zticks=[])
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=50, azim=-65)
    verdict = "LOCKED" if state.locked else f"free ({state.margin_degrees:.0f}° from lock)"
    ax.set_title(f"XYZ (30, {middle}, 0): {verdict}", fontsize=11)
fig.suptitle(
    "rings: x outer (red, solid), y middle (green, dotted), z inner (blue, dashed);"
    " arrows: each ring's axis",
    fontsize=10,
)
plt.show()
