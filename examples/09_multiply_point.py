"""
MultiplyPoint, MultiplyPoint3x4, MultiplyVector
===============================================

Slide "MultiplyPoint": MultiplyPoint (generic), MultiplyPoint3x4 (fast), MultiplyVector.
"""
# needs: Matrix4x4

import armillary as am

V = am.Vector3
m = am.Matrix4x4.trs(V(1, 2, 3), am.Quaternion.euler(0, 90, 0), V(2, 2, 2))
print("TRS.multiply_point((1,0,0))     =", m.multiply_point(V(1, 0, 0)))
print("TRS.multiply_point3x4((1,0,0))  =", m.multiply_point3x4(V(1, 0, 0)), " (same: affine)")
print("TRS.multiply_vector((1,0,0))    =", m.multiply_vector(V(1, 0, 0)), " (no translation)")
p = am.Matrix4x4.perspective(90, 1, 1, 10)
print("P.multiply_point((2,-1,-5))     =", p.multiply_point(V(2, -1, -5)), " (divides by w)")
print("P.multiply_point3x4((2,-1,-5))  =", p.multiply_point3x4(V(2, -1, -5)), " (wrong for P)")
