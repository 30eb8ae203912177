# triax series: one test per pressure on a shared sample, envelope.json with the angle.
source "$(dirname "$0")/common.sh"
"$triax" series "${tiny[@]}" --pressures 100,200 --out "$work/s" -q >"$work/stdout" \
  || fail "series exit $?"
for p in 100 200; do [ -s "$work/s/sigma3_${p}kPa/results.h5" ] || fail "no test at $p kPa"; done
python3 - "$work/s/envelope.json" <<'PY' || fail "envelope.json"
import json, sys
e = json.load(open(sys.argv[1]))
assert 10 < e["friction_angle_deg"] < 60, e
assert [round(t["sigma3_kpa"]) for t in e["tests"]] == [100, 200], e
# the envelope lies between the two tests' own peak angles (least squares through the origin)
phis = [t["peak_friction_angle_deg"] for t in e["tests"]]
assert min(phis) - 1e-6 <= e["friction_angle_deg"] <= max(phis) + 1e-6, (phis, e)
PY
grep -q "envelope through the origin" "$work/stdout" || fail "no envelope line"
echo "cli series: ok"
