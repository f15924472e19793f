"""
Unity's Quaternion API
======================

Slides "Unity Quaternion": Dot, Euler, AngleAxis (the slide writes AxisAngle: erratum E16),
LookRotation, FromToRotation, Slerp, Lerp.
"""

import armillary as am

Q, V = am.Quaternion, am.Vector3
print("Dot(identity, Euler(0,90,0))  =", Q.dot(Q.identity, Q.euler(0, 90, 0)))
print("Euler(30, 60, 45)             =", Q.euler(30, 60, 45))
print("AngleAxis(90, up)             =", Q.angle_axis(90, V.up))
print("LookRotation(right)           =", Q.look_rotation(V.right))
print("FromToRotation(up, forward)   =", Q.from_to_rotation(V.up, V.forward))
print("Slerp(identity, Ry90, 0.25)   =", Q.slerp(Q.identity, Q.euler(0, 90, 0), 0.25))
print("Lerp(identity, Ry90, 0.25)    =", Q.lerp(Q.identity, Q.euler(0, 90, 0), 0.25))
