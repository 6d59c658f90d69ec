#!/bin/sh
# Whole-process timing, side by side in one run on one machine: `accelcal uncertainty --mc M` on
# examples/yu-xiong-2018/k1-proper.toml (ten uncertain inputs) against the same JCGM 101
# computation in NumPy (bench/numpy_k1_mc.py), at M = 1e6 and 1e7. Prints the median of REPEAT
# runs of each and the ratio. Needs Debian's python3-numpy: scripts/install-deps --bench.
#
# Usage: bench/mc_side_by_side.sh [BUILD_DIR]      (REPEAT=5 by default)
set -eu
cd "$(dirname "$0")/.."
BUILD=${1:-build}
REPEAT=${REPEAT:-5}
ACCELCAL="$BUILD/apps/accelcal/accelcal"
MODEL=examples/yu-xiong-2018/k1-proper.toml
PYTHON=/usr/bin/python3

scripts/install-deps --bench >/dev/null
if [ ! -x "$ACCELCAL" ]; then
    cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build "$BUILD" --target accelcal
fi
if ! "$PYTHON" -c "import numpy" 2>/dev/null; then
    echo "mc_side_by_side: NumPy is still missing after scripts/install-deps --bench" >&2
    exit 2
fi

# Median wall time (s) of REPEAT runs of a command.
median() {
    for _ in $(seq "$REPEAT"); do
        start=$(date +%s.%N)
        "$@" >/dev/null
        end=$(date +%s.%N)
        echo "$end - $start" | bc -l
    done | sort -g | awk '{ t[NR] = $1 } END { print t[int((NR + 1) / 2)] }'
}

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "numpy:   $("$PYTHON" -c 'import numpy; print(numpy.__version__)')"
printf '%-10s %12s %12s %8s\n' "trials" "accelcal (s)" "numpy (s)" "ratio"
for m in 1000000 10000000; do
    a=$(median "$ACCELCAL" uncertainty "$MODEL" --mc "$m" --json)
    n=$(median "$PYTHON" bench/numpy_k1_mc.py "$m")
    printf '%-10s %12.3f %12.3f %8.1f\n' "$m" "$a" "$n" "$(echo "$n / $a" | bc -l)"
done
"$ACCELCAL" uncertainty "$MODEL" --mc 10000000 --json |
    "$PYTHON" -c 'import json, sys; o = json.load(sys.stdin)["monte_carlo"]["outputs"][0]; print("accelcal: M = 1e7, y = %.10e, u = %.6e, shortest 95 %% [%.10e, %.10e]" % (o["mean"], o["std_uncertainty"], *o["interval_shortest"]))'
"$PYTHON" bench/numpy_k1_mc.py 1e7
