# triax run writes results.h5 (readable names), curve.csv, summary.json with the keys.
source "$(dirname "$0")/common.sh"
"$triax" run "${tiny[@]}" --out "$work/out" 2>"$work/stderr" >"$work/stdout" || fail "run exit $?"
grep -q "\[shear\]\|done" "$work/stderr" || fail "no progress lines on stderr"
for f in results.h5 curve.csv summary.json; do [ -s "$work/out/$f" ] || fail "missing $f"; done
head -1 "$work/out/curve.csv" | grep -q "^step,time_s,eps1,epsv,eps3,sigma1_kpa,sigma3_kpa,q_kpa" \
  || fail "curve.csv header"
[ "$(wc -l <"$work/out/curve.csv")" -gt 25 ] || fail "too few curve rows"
python3 - "$work/out/summary.json" <<'PY' || fail "summary.json"
import json, sys
s = json.load(open(sys.argv[1]))
for k in ["sigma3_kpa", "young_modulus_mpa", "poisson_ratio", "peak_friction_angle_deg",
          "dilatancy_angle_deg", "peak_deviator_kpa", "axial_strain_at_peak", "initial_porosity",
          "particles", "steps", "wall_seconds"]:
    assert k in s, k
assert s["particles"] == 300 and s["status"] == "completed", s
assert abs(s["sigma3_kpa"] - 100) < 1e-9
assert s["young_modulus_mpa"] > 1 and 10 < s["peak_friction_angle_deg"] < 60, s
PY
h5dump -H "$work/out/results.h5" >"$work/h5" || fail "h5dump"
for name in 'DATASET "curve"' sigma1_pa 'GROUP "summary"' 'GROUP "snapshots"' '"isotropic"' '"final"'; do
  grep -q "$name" "$work/h5" || fail "h5dump shows no $name"
done
echo "cli run outputs: ok"
