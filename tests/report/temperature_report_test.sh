#!/bin/sh
# The report of a temperature campaign (issue 19): examples/long-form/sn3003-temperature.csv
# under the seed's plan. Its temperature section's charts are checked as a file (well-formed,
# nothing fetched, data drawn) and rendered in headless Chromium, with the scale-factor and bias
# coefficients of `tempco --json` on the same file in the rendered text.
# usage: temperature_report_test.sh ACCELCAL_BINARY OUT_DIR SOURCE_DIR
set -eu
bin=$1
out=$2
src=$3
here=$(dirname "$0")
mkdir -p "$out"
data="$src/examples/long-form/sn3003-temperature.csv"
"$bin" report --data "$data" --plan "$src/examples/yu-xiong-2018/plan.toml" --force \
    --html "$out/sn3003-report.html" >/dev/null
"$bin" tempco "$data" --resistance-ohm 500 --json >"$out/sn3003-tempco.json"
# The coefficients as the page shows them: three significant digits.
numbers=$(python3 - "$out/sn3003-tempco.json" <<'PY'
import json, sys
u = json.load(open(sys.argv[1]))["units"][0]
print(f"{u['scale_factor_tc_ppm_per_C']:.3g}")
print(f"{u['bias_tc_ug_per_C']:.3g}")
PY
)
echo "temperature coefficients from tempco --json:" $numbers
charts=chart-tempco-k1-SN3003,chart-tempco-k0-SN3003
python3 "$here/check_report.py" "$out/sn3003-report.html" --expect-charts "$charts"
set -- --expect-text "Temperature dependence"
for n in $numbers; do set -- "$@" --expect-text "$n"; done
python3 "$here/render_report.py" --chromium "${CHROMIUM:-chromium}" \
    --html "$out/sn3003-report.html" --out "$out" --expect-charts "$charts" "$@"
