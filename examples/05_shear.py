"""
Shear
=====

Slide "Shear": H_xy(theta) has cot(theta) at row 0, column 1; x' = x + y cot(theta).
"""
# needs: Matrix4x4

import math

import matplotlib.pyplot as plt
import numpy as np

import armillary as am

for theta in (30, 45, 60, 90):
    p = am.Matrix4x4.shear_xy(theta).multiply_point(am.Vector3(2, 3, 4))
    cot = 1 / math.tan(math.radians(theta))
    print(f"H_xy({theta}) (2,3,4) -> {p}   slide: x' = 2 + 3 cot = {2 + 3 * cot:.4f}")

# %%
# The unit square under H_xy(theta): points move along x in proportion to y, so the
# square leans over and its top edge slides by cot(theta); theta is the angle between
# the sheared side and the x axis. Area (det = 1) is kept.

square = [(0, 0), (1, 0), (1, 1), (0, 1), (0, 0)]
fig, ax = plt.subplots(figsize=(7, 3.6), layout="constrained")
for theta, colour in zip((90, 60, 45, 30), ("0.45", "tab:green", "tab:blue", "tab:purple")):
    h = am.Matrix4x4.shear_xy(theta)
    pts = np.array([h.multiply_point(am.Vector3(x, y, 0)) for x, y in square])
    ax.fill(pts[:, 0], pts[:, 1], color=colour, alpha=0.15)
    ax.plot(
        pts[:, 0], pts[:, 1], color=colour, lw=2, label=f"θ = {theta}°, det {h.determinant:.0f}"
    )
ax.set(aspect="equal", xlabel="x", ylabel="y", title="H_xy(θ): x' = x + y cot θ")
ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=9)
plt.show()
