"""Slides "Euler Angles" (the 12 axis orders), "Euler Angle Order" and "Vehicle Orientation":
Unity's Euler(x, y, z) is extrinsic "zxy" with (z, x, y) = intrinsic "YXZ" with (y, x, z).
"""
# needs: conversions

import armillary as am

angles = (30, 60, 45)
unity = am.Quaternion.euler(*angles)
print("Quaternion.euler(30, 60, 45)       =", unity)
print(
    "euler_to_quat((45, 30, 60), 'zxy') =",
    am.conversions.euler_to_quat((45, 30, 60), "zxy", degrees=True),
)
print(
    "euler_to_quat((60, 30, 45), 'YXZ') =",
    am.conversions.euler_to_quat((60, 30, 45), "YXZ", degrees=True),
)
for seq in "XYZ XZY XYX XZX YXZ YZX YXY YZY ZXY ZYX ZXZ ZYZ".split():
    q = am.conversions.euler_to_quat(angles, seq, degrees=True)
    same = q.angle(am.conversions.euler_to_quat(angles[::-1], seq[::-1].lower(), degrees=True))
    print(f"{seq}: {q}  (= extrinsic {seq[::-1].lower()} reversed: {same:.1e} deg apart)")
