"""Hierarchical Transformation (first slides): Plane, Capsule, Cube with a Mover, and a
Sphere under the Cube with an Orbit, updated every frame.

The Sphere's world matrix is always the Cube's world matrix times the Sphere's local TRS.
"""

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
