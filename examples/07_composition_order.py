"""
Composition order: RT, TR, TRS and SRT
======================================

Slide "Transformation Order Matters!": RT, TR, TRS and SRT applied to the origin cube.
Column vectors: ``A * B`` applies B first, so ``T * R * S`` scales, then rotates, then
translates.
"""
# needs: Matrix4x4

import matplotlib.pyplot as plt
import numpy as np

import armillary as am

m, V = am.Matrix4x4, am.Vector3
rz, t15 = m.rotate(am.Quaternion.euler(0, 0, 45)), m.translate(V(1.5, 0, 0))
t, s = m.translate(V(1, 2, -3)), m.scale(V(0.2, 0.2, 0.2))
corner = V(1, 1, 1)
for name, x in (("RT", rz * t15), ("TR", t15 * rz), ("TRS", t * rz * s), ("SRT", s * rz * t)):
    print(f"{name:3}: origin -> {x.multiply_point(V.zero)}, (1,1,1) -> {x.multiply_point(corner)}")
print("TRS == SRT:", t * rz * s == s * rz * t, "  slide: TRS != SRT")

# %%
# The unit cube (seen from the front, the x-y plane) under each product. The grey square
# is the cube before, the marked corner is (0.5, 0.5, z): it shows where the rotation
# turned the cube. Every point is ``M.multiply_point``'s.

square = [V(-0.5, -0.5, 0), V(0.5, -0.5, 0), V(0.5, 0.5, 0), V(-0.5, 0.5, 0), V(-0.5, -0.5, 0)]


def draw(ax, matrix, label, colour):
    pts = np.array([matrix.multiply_point(p) for p in square])
    ax.fill(pts[:, 0], pts[:, 1], color=colour, alpha=0.25)
    ax.plot(pts[:, 0], pts[:, 1], color=colour, lw=2, label=label)
    c = matrix.multiply_point(V(0.5, 0.5, 0))
    ax.plot(c.x, c.y, "o", color=colour, ms=7)


fig, (left, right) = plt.subplots(1, 2, figsize=(9, 4.4), layout="constrained")
for ax, pairs, title in (
    (
        left,
        (("R·T", rz * t15, "tab:blue"), ("T·R", t15 * rz, "tab:orange")),
        "R = Rz(45), T = (1.5, 0, 0)",
    ),
    (
        right,
        (("T·R·S", t * rz * s, "tab:blue"), ("S·R·T", s * rz * t, "tab:orange")),
        "T = (1, 2, −3), R = Rz(45), S = 0.2",
    ),
):
    draw(ax, m.identity, "before", "0.6")
    for label, matrix, colour in pairs:
        draw(ax, matrix, label, colour)
    ax.axhline(0, color="0.8", lw=0.8)
    ax.axvline(0, color="0.8", lw=0.8)
    ax.set(aspect="equal", xlabel="x", ylabel="y", title=title)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left")
plt.show()
