# triax calibrate recovers a known kn: the target E is what `triax run` gives with kn = 2e9 on
# a fixed 300-sphere packing; the calibration starts from kn = 9.6e8 with kn free alone and
# must find it within 3 %. Its verification and `triax series` of calibrated.toml agree.
source "$(dirname "$0")/common.sh"
py=/usr/bin/python3
pk=(--config "$src/assets/configs/quick.toml" --set "sample.packing_file=$src/tests/cli/data/tiny_packing_300.txt"
    --set test.axial_strain_max=0.02 --set test.snapshot_interval=0 -j 1)
"$triax" run "${pk[@]}" --set material.kn_pa=2e9 --set test.sigma3_kpa=150 -q --out "$work/ref" >/dev/null
E=$($py -c "import json;print(json.load(open('$work/ref/summary.json'))['young_modulus_mpa'])")
printf '# E of kn = 2e9 on the tiny packing\nsigma3_kPa,young_modulus_MPa\n150,%s\n' "$E" >"$work/target.csv"
"$triax" calibrate "${pk[@]}" --target "$work/target.csv" --out "$work/cal" --free kn \
  --refine-evaluations 4 2>"$work/err.txt" >"$work/out.txt" || fail "calibrate exit $?: $(tail -5 "$work/err.txt")"
for f in calibrated.toml calibration.csv calibration.h5 candidates.csv report.json journal.jsonl \
         verification/sigma3_150kPa/curve.csv; do
  [ -s "$work/cal/$f" ] || fail "missing $f"
done
$py - "$work/cal/report.json" "$E" <<'PY' || fail "kn not recovered: $(cat "$work/cal/report.json")"
import json, sys
r = json.load(open(sys.argv[1])); E = float(sys.argv[2])
kn = r["free"][0]["calibrated"]
print(f"calibrated kn = {kn:.4g} (true 2e9), {r['runs']['total']} DEM tests")
assert r["free"][0]["key"] == "material.kn_pa"
assert abs(kn / 2e9 - 1) < 0.03, kn
v = r["verification"]["per_target"][0]
# E(kn) on 300 spheres is rough at the 1 % level (measured: 32.48..32.99 MPa for kn =
# 1.98..2.01e9, not monotonic), so a kn within 0.5 % may miss the target E by ~1 %.
assert abs(v["young_modulus_MPa"] / E - 1) < 0.02, v
# The search's tests (the reach's design, run first, aside: one test per point here).
reach = r["reach"]["design_size"] if r.get("reach") else 0
assert r["runs"]["by_level"]["full_elastic"] >= 2 + reach and r["runs"]["total"] - reach <= 18, r["runs"]
PY
# Fig. 11 data around the result: E rises with kn (E ~ kn for the linear law)
$py - "$work/cal/figures/sensitivity.csv" <<'PY' || fail "sensitivity.csv: $(cat "$work/cal/figures/sensitivity.csv")"
import csv, sys
rows = sorted((float(r["material.kn_pa"]), float(r["young_modulus_MPa"])) for r in csv.DictReader(open(sys.argv[1])))
assert len(rows) == 3, rows
assert rows[0][1] < rows[1][1] < rows[2][1], rows
PY
# calibrated.toml runs as is, and `triax series` of it gives the verification's numbers.
"$triax" series --config "$work/cal/calibrated.toml" --pressures 150 -q -j 1 --out "$work/series" >"$work/series.txt"
$py - "$work/cal/report.json" "$work/series/envelope.json" <<'PY' || fail "series differs from the verification"
import json, sys
v = json.load(open(sys.argv[1]))["verification"]["per_target"][0]
s = json.load(open(sys.argv[2]))["tests"][0]
assert abs(s["young_modulus_mpa"] - v["young_modulus_MPa"]) < 1e-9 * abs(v["young_modulus_MPa"]), (s, v)
PY
# The verification's pressure folder is a run folder like the series' (one writer: app/session).
[ "$(ls "$work/cal/verification/sigma3_150kPa")" = "$(ls "$work/series/sigma3_150kPa")" ] \
  || fail "verification folder $(ls "$work/cal/verification/sigma3_150kPa" | tr '\n' ' ')against series $(ls "$work/series/sigma3_150kPa" | tr '\n' ' ')"
cmp -s "$work/cal/verification/sigma3_150kPa/curve.csv" "$work/series/sigma3_150kPa/curve.csv" \
  || fail "the verification's curve.csv differs from triax series'"
# the evaluation table: one row per DEM test with its fidelity level and errors
head -1 "$work/cal/calibration.csv" | grep -q "phase,level,evaluation,candidate,source,material.kn_pa,sigma3_kPa" \
  || fail "calibration.csv header: $(head -1 "$work/cal/calibration.csv")"
h5dump -H "$work/cal/calibration.h5" | grep -q '"young_modulus_MPa"' || fail "calibration.h5 lacks columns"
# The calibration's figure: the search, Fig. 11's E against kn from the sensitivity runs (all
# three completed here), the verification curve; PNG and SVG.
"$triax" plot "$work/cal" --what calibration --out "$work/fig/cal.svg" 2>"$work/plot.err" \
  || fail "triax plot calibration exit $?: $(cat "$work/plot.err")"
"$triax" plot "$work/cal" --what calibration --out "$work/fig/cal.png" --size 1200x800 2>>"$work/plot.err" \
  || fail "triax plot calibration png exit $?: $(cat "$work/plot.err")"
$py "$src/tests/plots/check_png.py" "$work/fig/cal.png" 1200 800 || fail "calibration png"
for text in "error against candidate" "best on the full sample" "E against kn" "verified 150 kPa" " DEM tests"; do
  grep -q "$text" "$work/fig/cal.svg" || fail "calibration figure lacks '$text'"
done
grep -q "E against kn (no completed test)" "$work/fig/cal.svg" && fail "E against kn drawn empty"
echo "cli calibrate kn: ok"
