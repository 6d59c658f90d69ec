#!/usr/bin/env python3
"""Writes a synthetic batch of N-position tumbles for the batch-fit benchmark.

Usage: bench/make_batch_csv.py UNITS POSITIONS OUT.csv
Each unit gets its own K1, K0, K2, K3, Kip and delta_o (output-axis mounting, R = 500 ohm) and
1 uV of noise on every reading; the file is the long form of docs/formats.md.
"""
import math
import random
import sys


def main():
    units, positions, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
    rng = random.Random(2024)
    with open(out, "w") as f:
        f.write("unit,run,angle_deg,output_V\n")
        for u in range(units):
            k1 = 1.0e-3 * (1 + 0.1 * rng.uniform(-1, 1))
            k0, k2, k3 = (rng.uniform(-1e-4, 1e-4), rng.uniform(-2e-5, 2e-5),
                          rng.uniform(-1e-5, 1e-5))
            kip, do = rng.uniform(-2e-5, 2e-5), rng.uniform(-1e-3, 1e-3)
            for k in range(positions):
                deg = 360.0 * k / positions
                ai, ap = math.sin(math.radians(deg)), -math.cos(math.radians(deg))
                a = k0 + ai + k2 * ai * ai + k3 * ai ** 3 + kip * ai * ap + do * ap
                e = 500.0 * k1 * a + rng.gauss(0.0, 1e-6)
                f.write(f"SN{u:05d},1,{deg:.6g},{e:.9f}\n")


if __name__ == "__main__":
    main()
