"""Slides "Rotation Vectors and Axis/Angle": R = I cos + Symmetric (1 - cos) + Skew sin.
The slide's expanded entry (1,3) has '- a_y sin'; it must be '+ a_y sin' (erratum E8).
"""
# needs: conversions

import math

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
