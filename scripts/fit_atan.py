#!/usr/bin/env python3
"""Prints the coefficients of orient::detail::atan_for_float (src/numeric.hpp): atan(r) = r·P(r²)
on r in [0, 1], P of degree DEGREE in s = r², found as the Chebyshev interpolant of
atan(√s)/√s on s in [0, 1] and rewritten in powers of s. That function's only singularity is
at s = −1, so the interpolant converges by 3 + 2√2 per degree; the largest relative error over
[0, 1] is printed with the coefficients. Needs numpy (Debian: python3-numpy).

    /usr/bin/python3 scripts/fit_atan.py [DEGREE]
"""
import sys

import numpy as np
from numpy.polynomial import chebyshev as ch
from numpy.polynomial import polynomial as po


def f(x):  # x in [−1, 1] ↦ s = (x + 1)/2 in [0, 1]: atan(√s)/√s, 1 at s = 0
    s = (x + 1) / 2
    r = np.sqrt(s)
    with np.errstate(invalid="ignore", divide="ignore"):
        v = np.arctan(r) / r
    return np.where(s > 0, v, 1.0)


def main():
    degree = int(sys.argv[1]) if len(sys.argv) > 1 else 10
    in_x = ch.cheb2poly(ch.chebinterpolate(f, degree))
    in_s, power = np.zeros(1), np.array([1.0])
    for c in in_x:  # substitute x = 2s − 1
        in_s = po.polyadd(in_s, c * power)
        power = po.polymul(power, [-1, 2])
    r = np.linspace(1e-9, 1, 400001)
    err = np.max(np.abs(r * po.polyval(r * r, in_s) - np.arctan(r)) / np.arctan(r))
    print(f"// degree {degree} in r², largest relative error {err:.2e}")
    print(", ".join(f"{c:.17g}" for c in in_s))


if __name__ == "__main__":
    main()
