"""
Catmull-Rom paths and path-controlled motion
============================================

Slides "Catmull-Rom Spline Interpolation" and "Path Controlled Translation & Rotation".

The curve passes through every control point; at P_i its tangent is (P_{i+1} - P_{i-1}) / 2
(uniform parameterisation). An object follows the path at constant speed, facing along it.
"""

import matplotlib.pyplot as plt
import numpy as np

from armillary import CatmullRom, PathMotion, Vector3, batch

points = [(0, 0, 0), (2, 1, 0), (4, 0, 2), (6, 2, 2), (8, 0, 0)]
curve = CatmullRom(points)  # uniform, as on the slide

for i, p in enumerate(points):
    print(f"curve({i}) = {curve(float(i))}   control point P{i} = {p}")
for i in range(1, len(points) - 1):
    slide = (np.array(points[i + 1]) - np.array(points[i - 1])) / 2
    print(f"tangent at P{i} = {curve.derivative(float(i))}   (P{i + 1} - P{i - 1}) / 2 = {slide}")

print(f"arc length = {curve.length:.6f}")

motion = PathMotion(CatmullRom(points, "centripetal"), speed=2.0, orientation="transport")
for t in (0.0, 1.0, 2.0, 3.0):
    position, rotation = motion(t)
    print(f"t = {t:.1f} s: position {position}, facing {rotation * Vector3.forward}")
positions, rotations = motion(np.linspace(0, 3, 31))
chords = np.linalg.norm(np.diff(positions, axis=0), axis=1)
print(f"straight-line step per 0.1 s: {chords.min():.4f} .. {chords.max():.4f}")
print("(the arc travelled per step is exactly 0.2; chords are shorter where the path bends)")

# %%
# The three parameterisations through unevenly spaced points: uniform (the slide's)
# overshoots where the points are close, centripetal stays closest to the control
# polygon and never loops, chordal swings widest. Seen from above (x, z).

uneven = [(0, 0, 0), (1, 0, 3), (1.6, 0, 3.2), (5, 0, 0), (6, 0, 3)]
fig, ax = plt.subplots(figsize=(8, 4.2), layout="constrained")
c = np.array(uneven)
ax.plot(c[:, 0], c[:, 2], "o:", color="0.5", ms=8, label="control points")
for kind, colour in (
    ("uniform", "tab:orange"),
    ("centripetal", "tab:blue"),
    ("chordal", "tab:green"),
):
    spline = CatmullRom(uneven, kind)
    p = np.asarray(spline.point(np.linspace(0, spline.segments, 300)))
    ax.plot(p[:, 0], p[:, 2], color=colour, lw=2, label=kind)
ax.set(aspect="equal", xlabel="x", ylabel="z", title="Catmull-Rom parameterisations")
ax.grid(alpha=0.3)
ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0))
plt.show()

# %%
# The object's frames along the centripetal path, every 0.3 s of the motion above
# (``orientation="transport"``): forward (blue, +z) along the tangent, up (green, +y)
# carried along without twisting, right (red, +x). Unity's (x, y, z) is drawn on
# matplotlib's (x, z, y) axes.


def to_mpl(p):
    return np.asarray(p, dtype=float)[..., [0, 2, 1]]


centripetal = CatmullRom(points, "centripetal")
fig = plt.figure(figsize=(9, 4.6), layout="constrained")
ax = fig.add_subplot(projection="3d")
ax.plot(*to_mpl(np.asarray(centripetal.point(np.linspace(0, 4, 200)))).T, color="k", lw=1.5)
ax.scatter(*to_mpl(np.array(points)).T, color="gold", edgecolor="k", s=50, depthshade=False)
times = np.arange(0.0, centripetal.length / 2.0, 0.3)  # the whole path at 2 units/s
frame_positions, frame_rotations = motion(times)
for position, m in zip(frame_positions, batch.quat_to_matrix(frame_rotations)):
    for k, colour in enumerate(("#dc3232", "#28aa3c", "#285ae6")):
        ax.quiver(*to_mpl(position), *to_mpl(0.6 * m[:, k]), color=colour, lw=1.8)
ax.set(xlim=(-0.5, 8.5), ylim=(-1, 3), zlim=(-0.5, 2.5), xlabel="x", ylabel="z", zlabel="y")
ax.set_box_aspect((9, 4, 3), zoom=1.35)
ax.view_init(elev=25, azim=-70)
ax.set_title("PathMotion(orientation='transport'): position and frame every 0.3 s")
plt.show()
