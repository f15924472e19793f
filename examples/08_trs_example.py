"""
The TRS example
===============

Slide "Composing Transformation - TRS matrix": p = (5, 0, 0), scale 1/5, rotate 45 about y,
translate (1, 2, -3): p' = (1.707, 2, -3.707); TRS(...) == Translate * Rotate * Scale.
"""
# needs: Matrix4x4

import matplotlib.pyplot as plt

import armillary as am

V, q = am.Vector3, am.Quaternion.euler(0, 45, 0)
m = am.Matrix4x4.trs(V(1, 2, -3), q, V(0.2, 0.2, 0.2))
m2 = (
    am.Matrix4x4.translate(V(1, 2, -3))
    * am.Matrix4x4.rotate(q)
    * am.Matrix4x4.scale(V(0.2, 0.2, 0.2))
)
print("m.multiply_point((5,0,0)) =", m.multiply_point(V(5, 0, 0)), "  slide: (1.707, 2, -3.707)")
print("m == m2:", m == m2)

# %%
# The point (5, 0, 0) through the three factors, right to left, seen from above (x, z):
# S scales it to (1, 0, 0), R turns it 45 degrees about y (clockwise seen from above, in
# Unity's left-handed frame) to (0.707, 0, -0.707), T moves it to (1.707, 2, -3.707).

steps = [("p", V(5, 0, 0))]
steps.append(("S·p", am.Matrix4x4.scale(V(0.2, 0.2, 0.2)).multiply_point(steps[-1][1])))
steps.append(("R·S·p", am.Matrix4x4.rotate(q).multiply_point(steps[-1][1])))
steps.append(("T·R·S·p", am.Matrix4x4.translate(V(1, 2, -3)).multiply_point(steps[-1][1])))
fig, ax = plt.subplots(figsize=(6.5, 5), layout="constrained")
for (_, a), (_, b) in zip(steps, steps[1:]):
    ax.annotate("", (b.x, b.z), (a.x, a.z), arrowprops={"arrowstyle": "->", "lw": 1.5})
for name, v in steps:
    ax.plot(v.x, v.z, "o", ms=8)
    ax.text(v.x + 0.15, v.z + 0.15, f"{name} = ({v.x:.3f}, {v.y:.3f}, {v.z:.3f})", fontsize=9)
ax.set(aspect="equal", xlabel="x", ylabel="z (forward)", xlim=(-0.5, 7.5), ylim=(-4.5, 1))
ax.set_title("TRS applied to (5, 0, 0): scale, then rotate, then translate")
ax.grid(alpha=0.3)
plt.show()
