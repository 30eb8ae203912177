# triax calibrate --strategy surrogate (a design, then a least-squares trust region on the
# modelled residuals) recovers a known kn and alpha: the targets are the E and nu that
# `triax series` gives with kn = 2e9, alpha = 0.1 on the fixed 300-sphere packing. The staged
# strategy runs on the same problem, and `triax plot --what progress` draws both on one
# figure (PNG and SVG; bad input exits 2). Without the reach (`--no-reach`): the surrogate's
# own design is under test here; with a reach, its design points stand in for it
# (tests/cli/reach_*.sh).
source "$(dirname "$0")/common.sh"
py=/usr/bin/python3
pk=(--config "$src/assets/configs/quick.toml" --set "sample.packing_file=$src/tests/cli/data/tiny_packing_300.txt"
    --set test.axial_strain_max=0.02 --set test.snapshot_interval=0 -j 1)
"$triax" series "${pk[@]}" --set material.kn_pa=2e9 --set material.alpha=0.1 --pressures 100,300 \
  -q --out "$work/known" >/dev/null
$py - "$work/known/envelope.json" >"$work/target.csv" <<'PY'
import json, sys
print("sigma3_kPa,young_modulus_MPa,poisson_ratio")
for t in json.load(open(sys.argv[1]))["tests"]:
    print(f"{t['sigma3_kpa']:g},{t['young_modulus_mpa']:.8g},{t['poisson_ratio']:.8g}")
PY
for s in surrogate staged; do
  "$triax" calibrate "${pk[@]}" --target "$work/target.csv" --out "$work/$s" --free kn,alpha \
    --strategy "$s" --no-sensitivity --no-reach 2>"$work/$s.err" >"$work/$s.out" \
    || fail "calibrate --strategy $s exit $?: $(tail -5 "$work/$s.err")"
done
grep -q "design: .* space-filling candidates" "$work/surrogate.err" || fail "no design phase: $(head "$work/surrogate.err")"
$py - "$work/surrogate/report.json" "$work/surrogate/candidates.csv" <<'PY' || fail "surrogate: $(cat "$work/surrogate/report.json")"
import csv, json, sys
r = json.load(open(sys.argv[1]))
cal = {f["key"]: f["calibrated"] for f in r["free"]}
print(f"surrogate: kn {cal['material.kn_pa']:.4g} (2e9), alpha {cal['material.alpha']:.4g} (0.1), "
      f"{r['runs']['total']} DEM tests {r['runs']['by_level']}")
assert abs(cal["material.kn_pa"] / 2e9 - 1) < 0.05, cal
assert abs(cal["material.alpha"] / 0.1 - 1) < 0.10, cal
assert r["verification"]["within_tolerance"], r["verification"]
phases = {row["phase"] for row in csv.DictReader(open(sys.argv[2]))}
assert {"design", "surrogate"} <= phases, phases
assert not phases & {"elastic", "joint", "refine"}, phases
PY
# The progress figure: both folders on one figure.
"$triax" plot "$work/staged" --what progress --with "$work/surrogate" --out "$work/fig/progress.png" \
  --size 1000x700 2>"$work/plot.err" || fail "plot progress exit $?: $(cat "$work/plot.err")"
$py "$src/tests/plots/check_png.py" "$work/fig/progress.png" 1000 700 || fail "progress png"
"$triax" plot "$work/staged" --what progress --with "$work/surrogate" --out "$work/fig/progress.svg" \
  2>>"$work/plot.err" || fail "plot progress svg exit $?: $(cat "$work/plot.err")"
for s in staged surrogate; do
  grep -q "$work/$s (" "$work/fig/progress.svg" || fail "no line labelled $s in progress.svg"
done
[ "$(grep -c '<polyline' "$work/fig/progress.svg")" -ge 2 ] || fail "progress.svg: fewer than two lines"
set +e
"$triax" plot "$work/staged" --what calibration --with "$work/surrogate" --out "$work/x.png" 2>"$work/e1"
[ $? -eq 2 ] || fail "--with without --what progress: not exit 2"
"$triax" plot "$work/staged" --what progress --with "$work/known" --out "$work/x.png" 2>"$work/e2"
[ $? -eq 2 ] && grep -q "candidates.csv" "$work/e2" || fail "--with a series folder: $(cat "$work/e2")"
"$triax" calibrate "${pk[@]}" --target "$work/target.csv" --out "$work/bad" --strategy fastest 2>"$work/e3"
[ $? -eq 2 ] || fail "--strategy fastest: not exit 2"
set -e
echo "PASS"
