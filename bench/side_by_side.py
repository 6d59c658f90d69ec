#!/usr/bin/python3
"""Every row of the speed table of docs/performance.md in one sitting: accelcal against its NumPy
twin, whole processes, the median wall time of REPEAT alternating pairs and the peak resident
memory of each, the ratio beside the goal.

Usage: bench/side_by_side.py [--build build] [--before OTHER_BUILD] [--repeat 5]
                             [--rows mc-heavy,mc-light,adev-1e7,adev-1e8]
With --before, a second build (an earlier commit's) runs in the same alternation, so that what a
change bought is measured in the same sitting as the ratio.
Needs Debian's python3-numpy (scripts/install-deps --bench) and a Release build.
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def run(cmd):
    """Wall time (s) and peak resident memory (MB) of one whole process."""
    start = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - start
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        sys.exit(f"side_by_side: {' '.join(cmd)} failed (exit {p.returncode}): "
                 f"{p.stderr.read().decode(errors='replace')}")
    return wall, usage.ru_maxrss / 1024.0


def record(path, n):
    """n standard normal float64 samples (seed 1), written once per sitting by a process of its
    own: the harness stays small, so that a child's peak resident memory (which counts what it
    shared with this process until its exec) and its start are its own."""
    subprocess.run(["/usr/bin/python3", "-c", f"""
import numpy as np
rng = np.random.default_rng(1)
with open({path!r}, "wb") as f:
    left = {n}
    while left:
        k = min(left, 10_000_000)
        rng.standard_normal(k).tofile(f)
        left -= k
"""], check=True)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--build", default=os.path.join(ROOT, "build"))
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--rows", default="mc-heavy,mc-light,adev-1e7,adev-1e8")
    p.add_argument("--before", help="another build directory, measured beside --build")
    a = p.parse_args()
    before = os.path.join(a.before, "apps", "accelcal", "accelcal") if a.before else None
    accelcal = os.path.join(a.build, "apps", "accelcal", "accelcal")
    py = "/usr/bin/python3"  # Debian's, with python3-numpy (scripts/install-deps --bench)
    tmp = tempfile.mkdtemp(prefix="accelcal-bench-")
    rows = {
        "mc-heavy": ("JCGM 101 MC, k1-proper.toml (ten inputs), 1e7 trials",
                     [accelcal, "uncertainty", os.path.join(ROOT, "examples/yu-xiong-2018/k1-proper.toml"),
                      "--mc", "10000000", "--json"],
                     [py, os.path.join(HERE, "numpy_k1_mc.py"), "1e7"], 20.0),
        "mc-light": ("JCGM 101 MC, k1-light.toml (six inputs, no encoder angles), 1e7 trials",
                     [accelcal, "uncertainty", os.path.join(HERE, "k1-light.toml"), "--mc",
                      "10000000", "--json"],
                     [py, os.path.join(HERE, "numpy_k1_mc.py"), "1e7", "1", "--light"], 15.0),
        "adev-1e7": ("overlapping ADEV, octave tau, 1e7 float64 samples",
                     [accelcal, "allan", os.path.join(tmp, "rec7.f64"), "--rate-hz", "100"],
                     [py, os.path.join(HERE, "numpy_oadev.py"), os.path.join(tmp, "rec7.f64"), "100"],
                     20.0),
        "adev-1e8": ("overlapping ADEV, octave tau, 1e8 float64 samples",
                     [accelcal, "allan", os.path.join(tmp, "rec8.f64"), "--rate-hz", "100"],
                     None, None),
    }
    wanted = [r for r in a.rows.split(",") if r]
    if "adev-1e7" in wanted:
        record(os.path.join(tmp, "rec7.f64"), 10_000_000)
    if "adev-1e8" in wanted:
        record(os.path.join(tmp, "rec8.f64"), 100_000_000)
    numpy_version = subprocess.run([py, "-c", "import numpy; print(numpy.__version__)"],
                                   capture_output=True, text=True, check=True).stdout.strip()
    print(f"machine: {os.cpu_count()} cores; numpy {numpy_version}; "
          f"median of {a.repeat} alternating pairs, whole processes")
    head = "| work |" + (" before (s) | peak MB |" if before else "")
    print(head + " accelcal (s) | peak MB | NumPy (s) | peak MB | ratio | goal |")
    print("|---" * (9 if before else 7) + "|")
    for key in wanted:
        title, ours, theirs, goal = rows[key]
        earlier = [before] + ours[1:] if before else None
        for cmd in (earlier, ours, theirs):  # the files into the page cache, programs into memory
            if cmd:
                run(cmd)
        sides = {"before": earlier, "ours": ours, "numpy": theirs}
        times = {k: [] for k in sides}
        mem = {k: 0.0 for k in sides}
        for _ in range(a.repeat):
            for k, cmd in sides.items():
                if cmd:
                    t, m = run(cmd)
                    times[k].append(t)
                    mem[k] = max(mem[k], m)

        def cell(k):
            med = statistics.median(times[k])
            spread = f" ({min(times[k]):.3f}–{max(times[k]):.3f})" if not theirs else ""
            return f" {med:.3f}{spread} | {mem[k]:.0f} |"

        line = f"| {title} |" + (cell("before") if before else "") + cell("ours")
        if theirs:
            ratio = statistics.median(times["numpy"]) / statistics.median(times["ours"])
            line += cell("numpy") + f" {ratio:.1f}× | ≥ {goal:g}× |"
        else:
            line += " — | — | — | ≤ 1.0 s |"
        print(line)
    for f in ("rec7.f64", "rec8.f64"):
        if os.path.exists(os.path.join(tmp, f)):
            os.remove(os.path.join(tmp, f))
    os.rmdir(tmp)


if __name__ == "__main__":
    main()
