#!/bin/sh
# The seed paper's report as `accelcal demo` writes it, checked as a file (well-formed, no
# external reference, charts with data, numbers equal to the JSON's) and rendered in headless
# Chromium to a PNG and a PDF (no console message, every chart, the key numbers).
# usage: seed_report_test.sh ACCELCAL_BINARY OUT_DIR
set -eu
bin=$1
out=$2
here=$(dirname "$0")
mkdir -p "$out"
"$bin" demo --json --force --report "$out/yu-xiong-2018-report.html" >"$out/demo.json"
# The key numbers, from the demo's JSON (not from the report): each unit's mean K1 to the
# decimal place of U's second digit, U itself, and u_c.
numbers=$(python3 - "$out/demo.json" <<'PY'
import json, math, sys
j = json.load(open(sys.argv[1]))
k1 = [o for o in j["station_budget"]["proper_budget"]["outputs"] if o["name"] == "K1"][0]
U = k1["expanded_uncertainty"]
place = math.floor(math.log10(U)) - 1
U2 = round(U / 10 ** place) * 10 ** place
decimals = -(math.floor(math.log10(U2)) - 1)
out = [f"{U2:.{decimals}f}", f"{k1['std_uncertainty']:.2e}"]
for s in j["summaries"]:
    if s["quantity"] == "k1_mA_per_g":
        out.append(f"{s['mean']:.{decimals}f}")
print("\n".join(out))
PY
)
echo "key numbers from the demo's JSON:" $numbers
charts=chart-pareto,chart-residuals,chart-run-001,chart-run-002,chart-mc
python3 "$here/check_report.py" "$out/yu-xiong-2018-report.html" --expect-charts "$charts"
set --
for n in $numbers; do set -- "$@" --expect-text "$n"; done
python3 "$here/render_report.py" --chromium "${CHROMIUM:-chromium}" \
    --html "$out/yu-xiong-2018-report.html" --out "$out" --expect-charts "$charts" "$@"
