"""
Quaternion conversions
======================

Slides "Quaternions as Rotations", "Quaternion to Matrix", "Quaternion to Axis/Angle",
"Matrix to Quaternion" (the slide's indices are transposed, z has a typo: erratum E9).
"""
# needs: quat_to_matrix

import math

import numpy as np

import armillary as am

q = am.Quaternion.angle_axis(120, am.Vector3(1, 1, 1))
print("angle_axis(120, (1,1,1)) =", q, "  slide: (a sin 60, cos 60)")
angle, axis = q.to_angle_axis()
print("to_angle_axis            =", angle, axis, "  slide: 2 acos(w), v / sin(acos(w))")
m = np.asarray(am.quat_to_matrix(am.Quaternion.euler(30, 60, 45)))
print("quat_to_matrix(Euler(30,60,45)) =\n", m.round(4))
print("matrix_to_quat back =", am.matrix_to_quat(m))
w = math.sqrt(1 + np.trace(m)) / 2
x, y, z = (
    (m[1, 2] - m[2, 1]) / (4 * w),
    (m[2, 0] - m[0, 2]) / (4 * w),
    (m[0, 1] - m[1, 2]) / (4 * w),
)
print(f"slide's formula     = ({x:.4f}, {y:.4f}, {z:.4f}, {w:.4f})  (wrong)")
