"""
Axis/angle and Rodrigues' formula
=================================

Slides "Rotation Vectors and Axis/Angle": R = I cos + Symmetric (1 - cos) + Skew sin.
The slide's expanded entry (1,3) has '- a_y sin'; it must be '+ a_y sin' (erratum E8).
"""
# needs: conversions

import math

import matplotlib.pyplot as plt
import numpy as np

import armillary as am

a = np.array([1.0, 2.0, 3.0]) / math.sqrt(14)
th = math.radians(60)
r = np.asarray(am.conversions.axis_angle_to_matrix(a, 60, degrees=True))
built = (
    np.eye(3) * math.cos(th)
    + np.asarray(am.symmetric(a)) * (1 - math.cos(th))
    + np.asarray(am.skew(a)) * math.sin(th)
)
print("axis_angle_to_matrix(a, 60) =\n", r.round(4))
print("equals I cos + Sym (1-cos) + Skew sin:", np.allclose(r, built))
slide_entry = a[0] * a[2] * (1 - math.cos(th)) - a[1] * math.sin(th)
print(f"R[0,2] = {r[0, 2]:.4f}; the slide's '- a_y sin' gives {slide_entry:.4f}")
print("rotvec_to_quat(a * pi/3) =", am.rotvec_to_quat(a * th))

# %%
# Rodrigues' construction for a vector v turned by 60 degrees about the unit axis a: v is
# split into its part along the axis, ``(a · v) a``, which stays, and its part across it,
# ``v⊥``, which turns in the plane across the axis into ``v⊥ cos θ + (a × v) sin θ``. Their
# sum is ``R v``, the matrix above times v; the tip of v moves on a circle about the axis.
# Unity's (x, y, z) is drawn on matplotlib's (x, z, y) axes.


def to_mpl(p):
    return np.asarray(p, dtype=float)[..., [0, 2, 1]]


v = np.array([1.0, 0.8, 0.2])
along = a.dot(v) * a
across = v - along
cross = np.cross(a, v)  # the component formula, as Vector3.cross
turned = r @ v
circle = np.array(
    [along + across * math.cos(t) + cross * math.sin(t) for t in np.linspace(0, 2 * math.pi, 90)]
)
fig = plt.figure(figsize=(9, 6), layout="constrained")
ax = fig.add_subplot(projection="3d")
arrows = (
    ((0, 0, 0), v, "tab:blue", "v"),
    ((0, 0, 0), turned, "tab:red", "R v"),
    ((0, 0, 0), along, "0.4", "(a·v) a"),
    (along, across, "tab:cyan", "v⊥"),
    (along, cross, "tab:green", "a × v"),
    (along, turned - along, "tab:orange", "v⊥ cos θ + (a × v) sin θ"),
)
line = to_mpl(np.array([-0.9 * a, 1.5 * a]))
ax.plot(*line.T, color="k", lw=1.2, ls="-.", label="axis a")
for start, vec, colour, label in arrows:
    s, d = to_mpl(start), to_mpl(vec)
    ax.quiver(
        *s, *d, color=colour, lw=3 if colour == "0.4" else 2.2, arrow_length_ratio=0.1, label=label
    )
c = to_mpl(circle)
ax.plot(c[:, 0], c[:, 1], c[:, 2], color="0.5", lw=1, ls="--", label="path of the tip")
ax.set(xlim=(-1, 1), ylim=(-1, 1), zlim=(-1, 1), xlabel="x", ylabel="z", zlabel="y (up)")
ax.set(xticks=[-1, 0, 1], yticks=[-1, 0, 1], zticks=[-1, 0, 1])
ax.set_box_aspect((1, 1, 1))
ax.view_init(elev=25, azim=-50)
fig.legend(loc="outside right center", fontsize=9)
ax.set_title("R v = v cos θ + (a × v) sin θ + a (a · v)(1 − cos θ), θ = 60°")
plt.show()
