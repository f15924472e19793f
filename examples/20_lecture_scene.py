"""
The lecture's scene over time
=============================

Hierarchical Transformation (first slides): Plane, Capsule, Cube with a Mover, and a
Sphere under the Cube with an Orbit, updated every frame.

The Sphere's world matrix is always the Cube's world matrix times the Sphere's local TRS.
"""

import matplotlib.pyplot as plt
import numpy as np

import armillary as am

scene = am.scene.lecture()
cube = scene.find("Cube")
sphere = scene.find("Cube/Sphere")

result = scene.run(2.0, fps=30)  # records every node, every frame
i_cube, i_sphere = result.names.index("Cube"), result.names.index("Sphere")
for frame in range(0, len(result.times), 15):
    print(
        f"t = {result.times[frame]:.2f} s  Cube {np.round(result.positions[frame, i_cube], 3)}"
        f"  Sphere {np.round(result.positions[frame, i_sphere], 3)}"
    )

local = am.Matrix4x4.trs(
    sphere.transform.local_position, sphere.transform.local_rotation, sphere.transform.local_scale
)
print(
    "Cube world x Sphere local == Sphere world:",
    cube.transform.local_to_world_matrix * local == sphere.transform.local_to_world_matrix,
)

# %%
# Four seconds of the scene, seen from above: the Cube (Mover) slides back and forth
# along x, the Sphere (Orbit, a child of the Cube) circles it, so its world path is a
# circle carried along by its parent. Right: the world x of both against time.

scene = am.scene.lecture()  # from t = 0 again
result = scene.run(4.0, fps=60)
cube_xz = result.positions[:, i_cube][:, [0, 2]]
sphere_xz = result.positions[:, i_sphere][:, [0, 2]]
fig, (top, side) = plt.subplots(
    1, 2, figsize=(10, 4.0), layout="constrained", width_ratios=(1.4, 1)
)
top.plot(*cube_xz.T, color="tab:red", lw=3, label="Cube (Mover)")
points = top.scatter(*sphere_xz.T, c=result.times, cmap="viridis", s=8, label="Sphere (Orbit)")
for k in range(0, len(result.times), 30):
    top.plot(*np.array([cube_xz[k], sphere_xz[k]]).T, color="0.6", lw=0.8)
fig.colorbar(points, ax=top, label="time (s)")
top.set(aspect="equal", xlabel="x", ylabel="z", title="from above: world positions")
top.legend(loc="upper left", fontsize=8)
side.plot(result.times, result.positions[:, i_cube, 0], color="tab:red", label="Cube x")
side.plot(result.times, result.positions[:, i_sphere, 0], color="tab:blue", label="Sphere x")
side.set(xlabel="time (s)", ylabel="world x", title="x against time")
side.grid(alpha=0.3)
side.legend()
plt.show()
