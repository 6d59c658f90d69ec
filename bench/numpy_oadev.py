#!/usr/bin/python3
"""Overlapping Allan deviation at octave tau in NumPy, as a competent user writes it: the phase
as a cumulative sum, each tau's second differences on whole arrays (IEEE 1139 / Riley 2008 eq.
(14) in phase form). The twin of `accelcal allan RECORD.f64 --rate-hz R` (bench/side_by_side.py).

Usage: numpy_oadev.py RECORD.f64 RATE_HZ   (prints tau and ADEV for each octave)
"""
import sys

import numpy as np


def main() -> None:
    y = np.fromfile(sys.argv[1], dtype=np.float64)
    rate = float(sys.argv[2])
    tau0 = 1.0 / rate
    x = np.concatenate(([0.0], np.cumsum(y) * tau0))
    n = x.size
    m = 1
    while m <= (y.size - 1) // 2:
        d = x[2 * m:] - 2.0 * x[m:-m] + x[: -2 * m]
        tau = m * tau0
        adev = np.sqrt(np.dot(d, d) / (2.0 * tau * tau * d.size))
        print(f"{tau:.6g} {adev:.10e}")
        m *= 2


if __name__ == "__main__":
    main()
