# triax calibrate with the sample's porosity free: every candidate grows its own sample
# (same seed, count, box and base material), so the search can move the packing density.
# The target E is what `triax run` gives at porosity 0.43 on 400 generated spheres; the
# calibration starts at 0.44 with porosity free alone and must find it within 0.004
# (E falls by ~11 MPa per 0.01 of porosity here). Its verification grows the calibrated
# porosity's sample and gives the candidate's numbers (to round-off). The folder copied
# elsewhere (its grown samples inside it) replays its whole journal there.
source "$(dirname "$0")/common.sh"
py=/usr/bin/python3
g=(--config "$src/assets/configs/quick.toml" --set sample.count=400 --set "sample.size_m=[0.6777,1.3554,0.6777]"
   --set test.axial_strain_max=0.02 --set test.snapshot_interval=0 -j 1)
"$triax" run "${g[@]}" --set sample.porosity=0.43 --set test.sigma3_kpa=150 -q --out "$work/ref" >/dev/null
E=$($py -c "import json;print(json.load(open('$work/ref/summary.json'))['young_modulus_mpa'])")
printf '# E of porosity 0.43\nsigma3_kPa,young_modulus_MPa\n150,%s\n' "$E" >"$work/target.csv"
"$triax" calibrate "${g[@]}" --set sample.porosity=0.44 --target "$work/target.csv" --out "$work/cal" \
  --free porosity --bounds porosity=0.415:0.45 --refine-evaluations 6 2>"$work/err.txt" >"$work/out.txt" \
  || fail "calibrate exit $?: $(tail -5 "$work/err.txt")"
grep -q "sample.porosity free: every candidate grows its own sample" "$work/err.txt" || fail "no note of per-candidate samples"
n=$(ls "$work/cal/samples" | grep -c '^full_porosity0\.4')
[ "$n" -ge 3 ] || fail "expected a sample per porosity tried, found $n: $(ls "$work/cal/samples")"
$py - "$work/cal/report.json" "$E" "$work/cal/calibrated.toml" <<'PY' || fail "porosity not recovered: $(cat "$work/cal/report.json")"
import json, sys, tomllib
r = json.load(open(sys.argv[1])); E = float(sys.argv[2])
f = r["free"][0]
print(f"calibrated porosity = {f['calibrated']:.4f} (true 0.43), {r['runs']['total']} DEM tests")
assert f["key"] == "sample.porosity" and abs(f["calibrated"] - 0.43) < 0.004, f
assert tomllib.load(open(sys.argv[3], "rb"))["sample"]["porosity"] == f["calibrated"]
v = r["verification"]["per_target"][0]
c = r["calibration_sample"]["per_target"][0]
# The verification grows the candidate's sample and starts from the grown world; the
# candidate started from that sample written as a packing (the same spheres, another
# contact order): the same numbers but for round-off growing over the test (~0.3 % here).
assert abs(v["young_modulus_MPa"] / c["young_modulus_MPa"] - 1) < 0.02, (v, c)
assert abs(v["young_modulus_MPa"] / E - 1) < 0.1, (v, E)
PY
# The figure adds E and psi against the porosity (the sensitivity runs move it alone).
"$triax" plot "$work/cal" --what calibration --out "$work/fig.svg" 2>"$work/plot.err" \
  || fail "triax plot calibration exit $?: $(cat "$work/plot.err")"
grep -q "E against porosity" "$work/fig.svg" || fail "the figure lacks the porosity panels"
grep -q "E against porosity (no completed test)" "$work/fig.svg" && fail "E against porosity drawn empty"
mkdir -p "$work/elsewhere" && cp -r "$work/cal" "$work/elsewhere/cal"
journaled=$(grep -c '"key"' "$work/cal/journal.jsonl")
"$triax" calibrate "${g[@]}" --set sample.porosity=0.44 --target "$work/target.csv" --out "$work/elsewhere/cal" \
  --free porosity --bounds porosity=0.415:0.45 --refine-evaluations 6 2>"$work/copy.err" >/dev/null \
  || fail "calibrate in the copied folder exit $?: $(tail -5 "$work/copy.err")"
grep -q "reach: read .*elsewhere/cal/reach.json" "$work/copy.err" || fail "the copy ran its reach again"
$py - "$work/elsewhere/cal/report.json" "$journaled" <<'PY' || fail "the copied folder did not replay its journal"
import json, sys
cp = json.load(open(sys.argv[1]))["runs"]
print(f"copied folder: {cp['replayed_from_journal']} tests replayed (of {sys.argv[2]} journaled, "
      f"the reach's read from reach.json), {cp['run_this_session']} run (the verification)")
assert cp["replayed_from_journal"] > 0, cp
assert cp["run_this_session"] == cp["by_level"]["verify"], cp
PY
cmp -s <(grep -v '^#' "$work/cal/calibrated.toml") <(grep -v '^#' "$work/elsewhere/cal/calibrated.toml") \
  || fail "the copy's calibrated.toml differs"
echo "cli calibrate porosity: ok"
