"""
Translation and its inverse
===========================

Slide "Translation": T = Matrix4x4.Translate((dx, dy, dz)), T^-1 negates the column.
"""
# needs: Matrix4x4

import numpy as np

import armillary as am

t = am.Matrix4x4.translate(am.Vector3(1, 2, 3))
print("T =\n", np.asarray(t))
print("T.get_position()         =", t.get_position(), "  slide: (matrix[0,3], [1,3], [2,3])")
print("T.inverse.get_position() =", t.inverse.get_position(), "  slide: (-dx, -dy, -dz)")
print("T * T^-1 is identity:", (t * t.inverse).is_identity)
