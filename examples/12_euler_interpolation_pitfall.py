"""
Interpolating Euler angles: the pitfall
=======================================

Slide "Problem with Interpolating Euler Angles": (0,180,0) and (180,0,180) are the same
orientation, but their component-wise halfways to (0,0,0) are not; Slerp's halfway is.
"""

import matplotlib.pyplot as plt
import numpy as np

import armillary as am

e, ident = am.Quaternion.euler, am.Quaternion.identity
a, b = e(0, 180, 0), e(180, 0, 180)
print("angle((0,180,0), (180,0,180))  =", a.angle(b), "deg: same key")
half_a, half_b = e(0, 90, 0), e(90, 0, 90)
print("Euler halfways (0,90,0), (90,0,90): angle between them =", half_a.angle(half_b), "deg")
print("  turned from start:", ident.angle(half_a), "and", ident.angle(half_b), "deg")
for key in (a, b):
    mid = ident.slerp(key, 0.5)
    print("Slerp halfway:", mid, " turned", ident.angle(mid), "deg, left", mid.angle(key), "deg")

# %%
# The angle turned from the start (0, 0, 0) against t, blending the Euler angles
# component-wise toward each of the two (equal) keys, and along Slerp. The two Euler
# blends end at the same orientation but travel different paths (the first is Slerp's
# path here, a turn about y alone; the second is not); Slerp turns at a
# constant rate along the shortest one.

ts = np.linspace(0, 1, 101)
fig, ax = plt.subplots(figsize=(7, 4), layout="constrained")
for key, colour in (((0, 180, 0), "tab:orange"), ((180, 0, 180), "tab:red")):
    blend = [ident.angle(e(*(np.asarray(key) * t))) for t in ts]
    ax.plot(ts, blend, color=colour, lw=2, label=f"Euler blend to {key}")
ax.plot(ts, [ident.angle(ident.slerp(a, float(t))) for t in ts], "k--", lw=2, label="Slerp")
ax.set(xlabel="t", ylabel="angle from the start (deg)", xlim=(0, 1))
ax.grid(alpha=0.3)
ax.legend()
ax.set_title("Euler(0,180,0) and Euler(180,0,180) are one key; their blends are not one path")
plt.show()
