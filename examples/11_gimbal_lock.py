"""Slide "Gimbal Lock": rotate 30 about X, then 90 about Y; the current Z axis lines up with
X0, and rotating about Z turns the same degree of freedom as rotating about X.
"""
# needs: conversions

import armillary as am

q = am.conversions.euler_to_quat((30, 90, 0), "XYZ", degrees=True)
print("current Z axis  =", q * am.Vector3.forward, "  slide: in line with X0")
lock = am.gimbal_lock(q, "XYZ")
print("gimbal_lock     =", lock.locked, f"(margin {lock.margin_degrees:.3g} deg)")
print(
    "XYZ(30,90,0) vs XYZ(20,90,10):",
    q.angle(am.conversions.euler_to_quat((20, 90, 10), "XYZ", degrees=True)),
    "deg",
)
print(
    "decoded back    =", am.conversions.quat_to_euler(q, "XYZ", degrees=True), "-", lock.assumption
)
