"""
Squad through keys
==================

Slides "Why SQUAD?" and "Squad". Slerp between keys turns abruptly at every key; squad
bends smoothly through them:
``a_i = q_i * exp(-(log(q_i^-1 q_{i-1}) + log(q_i^-1 q_{i+1})) / 4)`` and
``Squad(q_i, q_{i+1}, a_i, a_{i+1}, t) =
slerp(slerp(q_i, q_{i+1}, t), slerp(a_i, a_{i+1}, t), 2t(1-t))``.
"""

import matplotlib.pyplot as plt
import numpy as np

from armillary import Quaternion, QuatTrack, SquadSpline, Vector3

keys = [Quaternion.euler(0, 0, 0), Quaternion.euler(0, 90, 0), Quaternion.euler(90, 90, 0)]
times = [0.0, 1.0, 2.0]
spline = SquadSpline(times, keys)
linear = QuatTrack(times, keys, interpolation="linear")  # piecewise slerp

for t, k in zip(times, keys):
    print(f"squad({t}) == key {t}: {spline(t) == k}")


def angular_velocity_jump(curve, t, h=1e-4):
    """Angle turned just after t minus just before, per unit time: 0 when the curve is C1."""
    before = Quaternion.angle(Quaternion(*curve(t - h)), Quaternion(*curve(t)))
    after = Quaternion.angle(Quaternion(*curve(t)), Quaternion(*curve(t + h)))
    axis_before = np.asarray(curve(t)) - np.asarray(curve(t - h))
    axis_after = np.asarray(curve(t + h)) - np.asarray(curve(t))
    return abs(after - before) / h, float(np.linalg.norm(axis_after - axis_before) / h)


print("change of direction at the middle key (per unit time):")
print(f"  piecewise slerp: {angular_velocity_jump(lambda t: linear(np.array([t]))[0], 1.0)[1]:.4f}")
print(f"  squad:           {angular_velocity_jump(lambda t: spline(np.array([t]))[0], 1.0)[1]:.4f}")

# %%
# Where a pointer fixed to the object points, along piecewise Slerp and along squad,
# through the three keys (black dots): Slerp follows great arcs and turns a corner at the
# middle key, squad passes the same keys on a smooth curve.
# Unity's (x, y, z) is drawn on matplotlib's (x, z, y) axes.


def to_mpl(p):
    return np.asarray(p, dtype=float)[..., [0, 2, 1]]


pointer = Vector3(0.3, 0.4, 1.0).normalized
fine = np.linspace(0.0, 2.0, 161)
fig = plt.figure(figsize=(7, 6), layout="constrained")
ax = fig.add_subplot(projection="3d")
u, w = np.meshgrid(np.linspace(0, np.pi, 20), np.linspace(0, 2 * np.pi, 40))
ax.plot_wireframe(np.sin(u) * np.cos(w), np.sin(u) * np.sin(w), np.cos(u), color="0.88", lw=0.5)
for name, curve, colour, ls in (
    ("piecewise Slerp", linear, "tab:orange", "--"),
    ("Squad", spline, "tab:blue", "-"),
):
    dirs = np.array([np.asarray(Quaternion(*q) * pointer) for q in curve(fine)])
    ax.plot(*to_mpl(dirs).T, ls, color=colour, lw=2.5, label=name)
tips = to_mpl(np.array([np.asarray(k * pointer) for k in keys]))
ax.scatter(*tips.T, color="k", s=40, depthshade=False, label="keys")
ax.set(xlim=(-1, 1), ylim=(-1, 1), zlim=(-1, 1), xticks=[], yticks=[], zticks=[])
ax.set_box_aspect((1, 1, 1), zoom=1.1)
ax.view_init(elev=30, azim=-20)
ax.legend(loc="upper left")
ax.set_title("a pointer on the object, keys Euler(0,0,0), (0,90,0), (90,90,0)")
plt.show()
