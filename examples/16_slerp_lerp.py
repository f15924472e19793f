"""
Lerp and Slerp
==============

Slides "LERP", "SLERP" (theta = acos(p.q), and negate for the short way: errata E12, E13).
"""

import math

import matplotlib.pyplot as plt
import numpy as np

import armillary as am

Q = am.Quaternion
ident, ry90, ry270 = Q.identity, Q.euler(0, 90, 0), Q.euler(0, 270, 0)
for t in (0.25, 0.5, 0.75):
    print(
        f"t={t}: Lerp turns {ident.angle(ident.lerp(ry90, t)):.3f} deg,"
        f" Slerp {ident.angle(ident.slerp(ry90, t)):.3f} deg"
    )
th = math.acos(ident.dot(ry270))
raw = (ident + ry270) * (math.sin(th / 2) / math.sin(th))
print("slide's Slerp to Euler(0,270,0) at 0.5 turns", ident.angle(raw), "deg (long way)")
print("Quaternion.slerp turns", ident.angle(ident.slerp(ry270, 0.5)), "deg (short way)")

# %%
# Both follow the same great arc, at different speeds. Left: where ``q(t) * forward``
# points for t = 0, 0.05, ..., 1 between the keys Euler(0, 0, 0) and Euler(60, 150, 0):
# Slerp's points (blue) are evenly spaced, normalised Lerp's (orange, drawn just outside
# the sphere) bunch at the ends and spread in the middle. Right: the angle turned from
# the first key against t, a straight line for Slerp.


def to_mpl(p):
    return np.asarray(p, dtype=float)[..., [0, 2, 1]]


key_b = Q.euler(60, 150, 0)
ts = np.linspace(0, 1, 21)
fig = plt.figure(figsize=(10, 4.4), layout="constrained")
ax = fig.add_subplot(1, 2, 1, projection="3d")
u, w = np.meshgrid(np.linspace(0, np.pi, 20), np.linspace(0, 2 * np.pi, 40))
ax.plot_wireframe(np.sin(u) * np.cos(w), np.sin(u) * np.sin(w), np.cos(u), color="0.85", lw=0.5)
for name, fn, radius, colour in (
    ("Slerp", Q.slerp, 1.0, "tab:blue"),
    ("Lerp (normalised)", Q.lerp, 1.1, "tab:orange"),
):
    dirs = to_mpl([np.asarray(fn(ident, key_b, float(t)) * am.Vector3.forward) for t in ts])
    ax.plot(*(dirs * radius).T, "o-", color=colour, ms=4, lw=1, label=name)
ax.set(xlim=(-1, 1), ylim=(-1, 1), zlim=(-1, 1), xticks=[], yticks=[], zticks=[])
ax.set_box_aspect((1, 1, 1), zoom=1.15)
ax.view_init(elev=25, azim=-70)
ax.legend(loc="upper left", fontsize=9)
ax.set_title("q(t) · forward, t in steps of 0.05")
ax2 = fig.add_subplot(1, 2, 2)
fine = np.linspace(0, 1, 201)
for name, fn, colour, ls in (
    ("Slerp", Q.slerp, "tab:blue", "-"),
    ("Lerp", Q.lerp, "tab:orange", "--"),
):
    ax2.plot(
        fine, [ident.angle(fn(ident, key_b, float(t))) for t in fine], ls, color=colour, label=name
    )
ax2.set(xlabel="t", ylabel="angle from the first key (deg)", xlim=(0, 1))
ax2.grid(alpha=0.3)
ax2.legend()
ax2.set_title(f"keys {ident.angle(key_b):.1f}° apart")
plt.show()
