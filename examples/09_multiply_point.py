"""
MultiplyPoint, MultiplyPoint3x4, MultiplyVector
===============================================

Slide "MultiplyPoint": MultiplyPoint (generic), MultiplyPoint3x4 (fast), MultiplyVector.
"""
# needs: Matrix4x4

import matplotlib.pyplot as plt

import armillary as am

V = am.Vector3
m = am.Matrix4x4.trs(V(1, 2, 3), am.Quaternion.euler(0, 90, 0), V(2, 2, 2))
print("TRS.multiply_point((1,0,0))     =", m.multiply_point(V(1, 0, 0)))
print("TRS.multiply_point3x4((1,0,0))  =", m.multiply_point3x4(V(1, 0, 0)), " (same: affine)")
print("TRS.multiply_vector((1,0,0))    =", m.multiply_vector(V(1, 0, 0)), " (no translation)")
p = am.Matrix4x4.perspective(90, 1, 1, 10)
print("P.multiply_point((2,-1,-5))     =", p.multiply_point(V(2, -1, -5)), " (divides by w)")
print("P.multiply_point3x4((2,-1,-5))  =", p.multiply_point3x4(V(2, -1, -5)), " (wrong for P)")

# %%
# A point and a direction under the TRS matrix above, seen from above (x, z):
# ``multiply_point`` scales, turns and moves the point; ``multiply_vector`` only scales and
# turns the direction (w = 0: no translation).

fig, ax = plt.subplots(figsize=(6, 4.6), layout="constrained")
p0, v0 = V(1, 0, 0), V(1, 0, 0)
p1, v1 = m.multiply_point(p0), m.multiply_vector(v0)
ax.plot([p0.x, p1.x], [p0.z, p1.z], "o", color="tab:blue", ms=8)
ax.annotate("", (p1.x, p1.z), (p0.x, p0.z), arrowprops={"arrowstyle": "->", "color": "0.5"})
ax.text(p0.x + 0.1, p0.z + 0.2, "point (1, 0, 0)", color="tab:blue")
ax.text(
    p1.x + 0.1, p1.z + 0.2, f"multiply_point: {tuple(round(c, 3) for c in p1)}", color="tab:blue"
)
for origin, v, colour, label in (
    ((0, 0), v0, "tab:orange", "direction (1, 0, 0)"),
    ((0, 0), v1, "tab:red", f"multiply_vector: {tuple(round(c, 3) for c in v1)}"),
):
    ax.annotate(
        "",
        (origin[0] + v.x, origin[1] + v.z),
        origin,
        arrowprops={"arrowstyle": "-|>", "color": colour, "lw": 2},
    )
    ax.text(origin[0] + v.x + 0.1, origin[1] + v.z - 0.3, label, color=colour)
ax.set(aspect="equal", xlabel="x", ylabel="z (forward)", xlim=(-1, 6), ylim=(-3, 4.5))
ax.set_title("TRS(t=(1,2,3), Euler(0,90,0), s=2): points vs directions")
ax.grid(alpha=0.3)
plt.show()
