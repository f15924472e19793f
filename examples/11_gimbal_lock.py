"""
Gimbal lock
===========

Slide "Gimbal Lock": rotate 30 about X, then 90 about Y; the current Z axis lines up with
X0, and rotating about Z turns the same degree of freedom as rotating about X.
"""
# needs: conversions

import matplotlib.pyplot as plt
import numpy as np

import armillary as am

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

colours = ("#dc3232", "#28aa3c", "#285ae6")
styles = ("-", (0, (1.2, 1.2)), (0, (5, 2)))


def to_mpl(p):
    return np.asarray(p, dtype=float)[..., [0, 2, 1]]


def ring(axis, radius, n=80):
    u, w = np.eye(3)[(axis + 1) % 3], np.eye(3)[(axis + 2) % 3]
    t = np.linspace(0, 2 * np.pi, n)
    return radius * (np.outer(np.cos(t), u) + np.outer(np.sin(t), w))


fig = plt.figure(figsize=(9, 4.8), layout="constrained")
for i, middle in enumerate((0, 90)):
    ax = fig.add_subplot(1, 2, i + 1, projection="3d")
    rotation = am.Quaternion.identity
    for k, angle in enumerate((30, middle, 0)):
        rotation = rotation * am.conversions.axis_angle_to_quat(np.eye(3)[k], angle, degrees=True)
        m = am.conversions.quat_to_matrix(rotation)
        r = to_mpl(ring(k, (1.0, 0.82, 0.64)[k]) @ m.T)
        ax.plot(r[:, 0], r[:, 1], r[:, 2], color=colours[k], ls=styles[k], lw=2.5)
        spin_axis = to_mpl(m[:, k] * (1.45, 1.3, 1.15)[k])
        ax.quiver(0, 0, 0, *spin_axis, color=colours[k], lw=(2, 2, 3.5)[k], arrow_length_ratio=0.1)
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
