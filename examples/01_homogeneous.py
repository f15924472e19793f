"""
Homogeneous coordinates
=======================

Slides "Homogeneous Coordinates" and "Matrices in Unity are column major".

(x, y, z) -> (x, y, z, 1) ~ (2x, 2y, 2z, 2); (x/w, y/w, z/w) <- (x, y, z, w);
M = translate 10 units in x: v' = M * (2, 6, -3, 1) = (12, 6, -3, 1).
"""
# needs: Matrix4x4

import matplotlib.pyplot as plt
import numpy as np

import armillary as am

p = am.Vector3(1, 2, 3)
print("point     ", am.Vector4.point(p), "  slide: (x, y, z, 1)")
print("direction ", am.Vector4.direction(p), "  slide: (x, y, z, 0)")
print("(2,4,6,2) ->", am.Vector4(2, 4, 6, 2).perspective_divide(), "  slide: (x/w, y/w, z/w)")
m = am.Matrix4x4.translate(am.Vector3(10, 0, 0))
print("M * v     ", m * am.Vector4(2, 6, -3, 1), "  slide: (12, 6, -3, 1)")
print("m[0, 3] =", m[0, 3], " m[12] =", m[12], "  (column-major: position in the last column)")

# %%
# Left: a point (w = 1) moves under the translation M, a direction (w = 0) does not: the
# translation is the last column of M, and w multiplies it. Right: the homogeneous
# (x, w) plane: every point of the ray through the origin, (kx, kw), is the same 3D point
# x/w, read off where the ray meets the line w = 1.

fig, (left, right) = plt.subplots(
    1, 2, figsize=(10, 4), layout="constrained", width_ratios=(1.6, 1)
)
point, direction = am.Vector4(2, 6, -3, 1), am.Vector4(2, 6, -3, 0)
for v, colour in ((point, "tab:blue"), (direction, "tab:orange")):
    moved = m * v
    if v.w == 1:
        left.plot([v.x, moved.x], [v.y, moved.y], "o", color=colour, ms=8)
        left.annotate(
            "", (moved.x, moved.y), (v.x, v.y), arrowprops={"arrowstyle": "->", "color": "0.5"}
        )
        left.text(v.x + 0.6, v.y - 1.0, f"point {tuple(v)}", color=colour, fontsize=9)
        left.text(
            moved.x,
            moved.y + 0.5,
            f"M·point = {tuple(moved)}",
            color=colour,
            ha="center",
            fontsize=9,
        )
    else:
        for base in ((0.0, 0.0), (10.0, 0.0)):
            left.annotate(
                "",
                (base[0] + v.x, base[1] + v.y),
                base,
                arrowprops={"arrowstyle": "-|>", "color": colour, "lw": 2},
            )
        left.text(12.8, 1.0, f"M·direction = {tuple(moved)}\n(unchanged)", color=colour)
left.set(xlim=(-3, 19), ylim=(-1, 8), aspect="equal", xlabel="x", ylabel="y")
left.set_title("M = translate(10, 0, 0), seen in the x-y plane")
left.grid(alpha=0.3)
xs = np.linspace(0, 3, 2)
for x, colour in ((1.0, "tab:blue"), (2.0, "tab:green"), (-1.5, "tab:purple")):
    right.plot(xs * x, xs, color=colour, lw=1.5)
    right.plot([x, 2 * x], [1, 2], "o", color=colour)
    right.text(x, 1.08, f"{x:g}", color=colour, ha="right")
right.axhline(1, color="k", lw=1)
right.text(3.2, 1.05, "w = 1", fontsize=10)
right.set(xlim=(-4.5, 6.5), ylim=(0, 3), xlabel="x", ylabel="w", title="(x, w) ~ (kx, kw)")
right.grid(alpha=0.3)
plt.show()
