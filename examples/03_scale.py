"""
Scale and its inverse
=====================

Slide "Scale": S = diag(sx, sy, sz, 1). The slide prints S^-1 = diag(1/sx, 1/sx, 1/sx, 1);
the right inverse is diag(1/sx, 1/sy, 1/sz, 1) (erratum E2 in docs/lecture.md).
"""
# needs: Matrix4x4

import numpy as np

import armillary as am

s = am.Matrix4x4.scale(am.Vector3(2, 4, 5))
print("diag(S.inverse)        =", np.diag(np.asarray(s.inverse)))
slide = np.diag([1 / 2, 1 / 2, 1 / 2, 1])
print("diag(S @ slide's S^-1) =", np.diag(np.asarray(s) @ slide), " (not the identity)")
