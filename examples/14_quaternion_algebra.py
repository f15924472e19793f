"""
Quaternion algebra
==================

Slides "Quaternions (Imaginary Space)", "Identity/Unit Quaternions", "Quaternion
Multiplication" and "Basic Quaternion Mathematics" (the inverse is ``q* / |q|^2``, erratum E11).
"""

import matplotlib.pyplot as plt
import numpy as np

import armillary as am

Q = am.Quaternion
i, j, k = Q(1, 0, 0, 0), Q(0, 1, 0, 0), Q(0, 0, 1, 0)
print("i*i =", i * i, " ijk =", i * j * k, "  slide: -1")
print("ij =", i * j, " ji =", j * i, "  slide: k = ij = -ji")
q = Q(1, 2, 3, 4)
print("|q| =", q.norm(), " normalized =", q.normalized)
print("conjugate =", q.conjugate(), " negation =", -q)
print("q * q.reciprocal()     =", q * q.reciprocal(), "  (q*/|q|^2)")
print("q * (q*/|q|), slide's  =", q * (q.conjugate() / q.norm()))
p, r = Q.euler(0, 90, 0), Q.euler(90, 0, 0)
print("Euler(0,90,0)*Euler(90,0,0) =", p * r, " (r acts first)")

# %%
# The multiplication table of 1, i, j, k, every product computed by armillary: row times
# column. The diagonal is -1 (i² = j² = k² = -1), and swapping the factors flips the sign
# (ij = k, ji = -k): the product is not commutative.

units = {"1": Q.identity, "i": i, "j": j, "k": k}


def name_of(q):
    for name, u in units.items():
        for sign, prefix in ((1, ""), (-1, "−")):
            if all(abs(a - sign * b) < 1e-12 for a, b in zip(q, u)):
                return prefix + name
    return str(q)


fig, ax = plt.subplots(figsize=(4.6, 4.2), layout="constrained")
names = list(units)
cells = [[name_of(units[r] * units[c]) for c in names] for r in names]
signs = np.array([[-1.0 if cell.startswith("−") else 1.0 for cell in row] for row in cells])
ax.imshow(signs, cmap="coolwarm_r", vmin=-2, vmax=2)
for r in range(4):
    for c in range(4):
        ax.text(c, r, cells[r][c], ha="center", va="center", fontsize=16, fontweight="bold")
ax.set_xticks(range(4), names, fontsize=13)
ax.set_yticks(range(4), names, fontsize=13)
ax.xaxis.tick_top()
ax.set_title("row × column", fontsize=11)
plt.show()
