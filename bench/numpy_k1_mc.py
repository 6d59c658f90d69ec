#!/usr/bin/env python3
"""JCGM 101 Monte Carlo of the seed's K1 model (examples/yu-xiong-2018/k1-proper.toml) in NumPy,
written as a competent user would: vectorised draws, the model on whole arrays, mean and standard
deviation, and the shortest 95 % coverage interval from a sort.

With --light, the light model of bench/k1-light.toml instead: the same equation without encoder
angles, K1 = [cos t0 (E90 - E270) - sin t0 (E180 - E0)] / (2 g R).

Usage: numpy_k1_mc.py M [SEED] [--light]   (prints u(y) and the shortest interval)
"""
import sys

import numpy as np

ARCSEC = np.pi / 648000.0


def main() -> None:
    light = "--light" in sys.argv
    args = [a for a in sys.argv[1:] if a != "--light"]
    m = int(float(args[0]))
    seed = int(args[1]) if len(args) > 1 else 1
    rng = np.random.default_rng(seed)

    def rect(value, half_width):
        return rng.uniform(value - half_width, value + half_width, m)

    e0 = rect(0.0, 7e-6)
    e90 = rect(0.1, 1.1e-5)
    e180 = rect(0.0, 7e-6)
    e270 = rect(-0.1, 1.1e-5)
    r = rect(500.0, 0.06) + rect(0.0, 0.0375)
    t0 = rect(0.0, 5e-6)
    g = 1.0
    c0 = np.cos(t0)
    s0 = np.sin(t0)
    if light:
        k1 = (c0 * (e90 - e270) - s0 * (e180 - e0)) / (2.0 * g * r)
    else:
        d = [rect(0.0, 10 * ARCSEC) + rect(0.0, 0.36 * ARCSEC) for _ in range(4)]
        k1 = (c0 * (e90 - e270) - s0 * (e180 - e0)) / (
            g * r * (c0 * (np.cos(t0 + d[1]) + np.cos(t0 + d[3])) + s0 * (np.sin(t0 + d[2]) + np.sin(t0 + d[0])))
        )

    mean = k1.mean()
    u = k1.std(ddof=1)
    y = np.sort(k1)
    q = int(0.95 * m + 0.5)
    widths = y[q:] - y[: m - q]
    r_best = int(np.argmin(widths))
    print(f"numpy: M = {m}, y = {mean:.10e}, u = {u:.6e}, shortest 95 % "
          f"[{y[r_best]:.10e}, {y[r_best + q]:.10e}]")


if __name__ == "__main__":
    main()
