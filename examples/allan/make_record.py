#!/usr/bin/env python3
"""Writes the sample static record of this directory: 60 s of an accelerometer's output read at
100 Hz across its sampling resistor, synthetic (not measured): 0.1 V plus white noise of 2 uV rms
(velocity random walk) and a random walk of 0.05 uV per sample (acceleration random walk).

  static-100hz.csv   a logger's CSV: time_s, output_V
  static-100hz.f64   the same outputs as raw little-endian float64

Deterministic (seed 1042): running it again writes the same files."""
import random
import struct

N, RATE = 6000, 100.0
rng = random.Random(1042)
walk = 0.0
values = []
for _ in range(N):
    walk += rng.gauss(0.0, 0.05e-6)
    values.append(0.1 + walk + rng.gauss(0.0, 2e-6))
with open("static-100hz.csv", "w", encoding="utf-8", newline="\n") as f:
    f.write("# Synthetic static record (examples/allan/make_record.py): 100 Hz, 60 s, output in V\n")
    f.write("time_s,output_V\n")
    for k, v in enumerate(values):
        f.write(f"{k / RATE:.2f},{v:.9f}\n")
with open("static-100hz.f64", "wb") as f:
    f.write(struct.pack(f"<{N}d", *[float(f"{v:.9f}") for v in values]))
