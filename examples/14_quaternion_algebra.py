"""
Quaternion algebra
==================

Slides "Quaternions (Imaginary Space)", "Identity/Unit Quaternions", "Quaternion
Multiplication" and "Basic Quaternion Mathematics" (the inverse is ``q* / |q|^2``, erratum E11).
"""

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
