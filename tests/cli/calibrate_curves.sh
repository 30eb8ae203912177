# triax calibrate against measured curves (--target-curves): the q(eps1) and epsv(eps1) of
# `triax run` with kn = 2e9 on a fixed 300-sphere packing, to 1 % axial strain, are the
# only target; starting from kn = 9.6e8 with kn free alone, the calibration must find kn
# within 3 %, its verification must fit the curves within 10 % of their scale, a rerun
# with the same arguments replays every test from the journal (the curve terms recomputed
# from the journaled curves) to the same kn, the figure draws the measured points, and bad
# curve files exit 2 naming line and column.
source "$(dirname "$0")/common.sh"
py=/usr/bin/python3
pk=(--config "$src/assets/configs/quick.toml" --set "sample.packing_file=$src/tests/cli/data/tiny_packing_300.txt"
    --set test.axial_strain_max=0.02 --set test.snapshot_interval=0 -j 1)
"$triax" run "${pk[@]}" --set material.kn_pa=2e9 --set test.sigma3_kpa=150 -q --out "$work/ref" >/dev/null
$py - "$work/ref/curve.csv" "$work/curves.csv" <<'PY'
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if float(r["eps1"]) <= 0.0101]
with open(sys.argv[2], "w") as f:
    f.write("# kn = 2e9 on the tiny packing, to 1 % axial strain\n")
    f.write("sigma3_kPa,axial_strain,deviator_kPa,volumetric_strain,note\n")
    for r in rows:
        f.write(f"150,{r['eps1']},{r['q_kpa']},{r['epsv']},dem\n")
PY
args=(calibrate "${pk[@]}" --target-curves "$work/curves.csv" --free kn --refine-evaluations 4
      --no-sensitivity)
"$triax" "${args[@]}" --out "$work/cal" >"$work/out.txt" 2>"$work/err.txt" \
  || fail "calibrate exit $?: $(tail -5 "$work/err.txt")"
grep -q "verification within tolerance" "$work/out.txt" || fail "not within tolerance: $(cat "$work/out.txt")"
[ -s "$work/cal/verification/sigma3_150kPa/target_curve.csv" ] || fail "no target_curve.csv"
head -1 "$work/cal/calibration.csv" | grep -q "err_q_curve_rel,err_epsv_curve_rel" \
  || fail "calibration.csv header: $(head -1 "$work/cal/calibration.csv")"
$py - "$work/cal/report.json" <<'PY' || fail "kn not recovered from the curves: $(cat "$work/cal/report.json")"
import json, sys
r = json.load(open(sys.argv[1]))
kn = r["free"][0]["calibrated"]
v = r["verification"]["per_target"][0]
print(f"calibrated kn = {kn:.4g} (true 2e9) from the curves, {r['runs']['total']} DEM tests; "
      f"verification misfit q {v['error_q_curve_rel']:.4f} epsv {v['error_epsv_curve_rel']:.4f}")
assert abs(kn / 2e9 - 1) < 0.03, kn
assert r["target_curves"].endswith("curves.csv"), r
assert r["tolerances"]["curve_rel"] == 0.1, r["tolerances"]
assert v["curve_points_q"] == 11 and v["curve_points_epsv"] == 11, v
assert v["error_q_curve_rel"] < 0.1 and v["error_epsv_curve_rel"] < 0.1, v
assert r["verification"]["within_tolerance"] is True, r["verification"]
# The start (kn = 9.6e8) was far off: its q term was well past the tolerance.
import csv
rows = list(csv.DictReader(open(sys.argv[1].replace("report.json", "calibration.csv"))))
first = [x for x in rows if x["candidate"] == "0"][0]
assert float(first["err_q_curve_rel"]) > 0.1, first
PY
# The rerun replays every search test from the journal and ends at the same kn.
cp "$work/cal/report.json" "$work/report1.json"
"$triax" "${args[@]}" --out "$work/cal" >"$work/out2.txt" 2>"$work/err2.txt" \
  || fail "rerun exit $?: $(tail -5 "$work/err2.txt")"
$py - "$work/cal/report.json" "$work/cal/journal.jsonl" "$work/report1.json" <<'PY' || fail "the rerun did not replay the curve terms"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["free"][0]["calibrated"] == json.load(open(sys.argv[3]))["free"][0]["calibrated"], r["free"]
lines = [json.loads(l) for l in open(sys.argv[2]) if '"key"' in l]
assert all("curve" in l and len(l["curve"]) >= 11 for l in lines), "a journal entry without its curve"
assert r["runs"]["run_this_session"] == 1 and r["runs"]["replayed_from_journal"] >= 5, r["runs"]
PY
grep -q "calibrated set in .* (1 DEM tests run" "$work/out2.txt" || fail "rerun: $(cat "$work/out2.txt")"
# The figure draws the measured points over the verified curve.
"$triax" plot "$work/cal" --what calibration --out "$work/fig.svg" 2>"$work/plot.err" \
  || fail "triax plot calibration exit $?: $(cat "$work/plot.err")"
grep -q "measured 150 kPa" "$work/fig.svg" || fail "the figure lacks the measured curve"
# Table and curves together: the table's E at 150 kPa and curves at another pressure; the
# calibration runs both pressures and reports both kinds of term.
printf "sigma3_kPa,young_modulus_MPa\n150,33\n" >"$work/table.csv"
sed 's/^150,/100,/' "$work/curves.csv" >"$work/curves100.csv"
"$triax" calibrate "${pk[@]}" --target "$work/table.csv" --target-curves "$work/curves100.csv" --free kn \
  --refine-evaluations 0 --no-sensitivity --out "$work/both" >/dev/null 2>"$work/both.err" \
  || fail "table + curves: $(tail -3 "$work/both.err")"
$py - "$work/both/report.json" <<'PY' || fail "table + curves report"
import json, sys
r = json.load(open(sys.argv[1]))
rows = {p["sigma3_kPa"]: p for p in r["verification"]["per_target"]}
assert set(rows) == {150.0, 100.0}, rows.keys()
assert "error_E_rel" in rows[150.0] and "error_q_curve_rel" not in rows[150.0], rows[150.0]
assert "error_q_curve_rel" in rows[100.0] and "error_E_rel" not in rows[100.0], rows[100.0]
PY
# Bad curve files: exit 2, the file, line and column named.
bad() {  # bad NAME CONTENT EXPECTED...
  local name=$1 content=$2; shift 2
  printf "%b" "$content" >"$work/$name.csv"
  set +e
  "$triax" calibrate "${pk[@]}" --target-curves "$work/$name.csv" --free kn --out "$work/bad_$name" >/dev/null 2>"$work/$name.err"
  local rc=$?
  set -e
  [ $rc -eq 2 ] || fail "$name: exit $rc, expected 2 ($(cat "$work/$name.err"))"
  for want in "$@"; do grep -qF -- "$want" "$work/$name.err" || fail "$name: '$want' not in: $(cat "$work/$name.err")"; done
}
bad no_eps1 "sigma3_kPa,deviator_kPa\n150,10\n" "no_eps1.csv:1:" "axial_strain"
bad no_quantity "sigma3_kPa,axial_strain\n150,0.001\n" "no_quantity.csv:1:" "neither 'deviator_kPa' nor 'volumetric_strain'"
bad falling "sigma3_kPa,axial_strain,deviator_kPa\n150,0.001,10\n150,0.002,20\n150,0.0015,25\n" \
  "falling.csv:4: column 2 (axial_strain)" "must rise"
bad percent "sigma3_kPa,axial_strain,deviator_kPa\n150,0,0\n150,2.5,20\n" "percent.csv:3: column 2 (axial_strain)" "not %"
bad text "sigma3_kPa,axial_strain,deviator_kPa\n150,0,0\n150,0.01,abc\n" "text.csv:3: column 3 (deviator_kPa)" "expected a number"
bad one_point "sigma3_kPa,axial_strain,deviator_kPa\n150,0.01,20\n" "one_point.csv:2: column 3 (deviator_kPa)" "one point"
bad flat "sigma3_kPa,axial_strain,volumetric_strain\n150,0,0\n150,0.01,0\n" "flat.csv:2: column 3 (volumetric_strain)" "flat"
set +e
"$triax" calibrate "${pk[@]}" --free kn --out "$work/none" >/dev/null 2>"$work/none.err"
rc=$?
set -e
[ $rc -eq 2 ] && grep -q "needs a target" "$work/none.err" || fail "no target: exit $rc: $(cat "$work/none.err")"
echo "cli calibrate curves: ok"
