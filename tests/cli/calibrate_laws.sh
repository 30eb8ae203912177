# triax calibrate --laws: the same target calibrated with each contact law. The target is
# what the Hertz-Mindlin law gives (E = 7e10 Pa grains) at 50 and 400 kPa on a fixed
# 300-sphere packing: its E rises about sixfold between them, the linear law's about
# twofold, so with one elastic parameter free per law (kn for linear, young for
# Hertz-Mindlin) Hertz-Mindlin must fit (its verification within 3 % of both targets; E
# depends only weakly on the grains' modulus here, so young itself is not pinned) and win
# by a wide margin, and DIR/calibrated.toml must be its set.
source "$(dirname "$0")/common.sh"
py=/usr/bin/python3
pk=(--config "$src/assets/configs/quick.toml" --set "sample.packing_file=$src/tests/cli/data/tiny_packing_300.txt"
    --set test.axial_strain_max=0.01 --set test.snapshot_interval=0 -j 1)
for p in 50 400; do
  "$triax" run "${pk[@]}" --set material.contact_law=hertz_mindlin --set material.young_pa=7e10 \
    --set test.sigma3_kpa=$p -q --out "$work/ref$p" >/dev/null || fail "reference run $p kPa exit $?"
done
E50=$($py -c "import json;print(json.load(open('$work/ref50/summary.json'))['young_modulus_mpa'])")
E400=$($py -c "import json;print(json.load(open('$work/ref400/summary.json'))['young_modulus_mpa'])")
printf '# E of Hertz-Mindlin grains with E = 7e10 Pa on the tiny packing\nsigma3_kPa,young_modulus_MPa\n50,%s\n400,%s\n' \
  "$E50" "$E400" >"$work/target.csv"
# The base config is linear with young = 3e10: the Hertz-Mindlin side starts 2.3x off.
"$triax" calibrate "${pk[@]}" --set material.young_pa=3e10 --target "$work/target.csv" \
  --out "$work/cal" --free kn --laws linear,hertz_mindlin --refine-evaluations 4 --no-sensitivity \
  2>"$work/err.txt" >"$work/out.txt" || fail "calibrate --laws exit $?: $(tail -5 "$work/err.txt")"
for f in laws.json laws.csv calibrated.toml linear/report.json hertz_mindlin/report.json \
         linear/calibrated.toml hertz_mindlin/calibrated.toml; do
  [ -s "$work/cal/$f" ] || fail "missing $f"
done
$py - "$work/cal" <<'PY' || fail "law comparison: $(cat "$work/cal/laws.json")"
import json, sys
d = sys.argv[1]
c = json.load(open(f"{d}/laws.json"))
hm = json.load(open(f"{d}/hertz_mindlin/report.json"))
lin = json.load(open(f"{d}/linear/report.json"))
assert hm["contact_law"] == "hertz_mindlin" and lin["contact_law"] == "linear", (hm["contact_law"], lin["contact_law"])
assert hm["free"][0]["key"] == "material.young_pa", hm["free"]
assert lin["free"][0]["key"] == "material.kn_pa", lin["free"]
young = hm["free"][0]["calibrated"]
print(f"hertz_mindlin: young = {young:.4g} (true 7e10); laws: {[(l['contact_law'], l['verification_objective']) for l in c['laws']]}")
for v in hm["verification"]["per_target"]:
    assert abs(v["young_modulus_MPa"] / v["target_young_modulus_MPa"] - 1) < 0.03, v
assert c["better_law"] == "hertz_mindlin", c["better_law"]
ratio = c["objective_ratio_to_better"]["linear"]
assert ratio > 10, ratio  # the linear law cannot follow a sixfold rise with one stiffness
objs = {l["contact_law"]: l["verification_objective"] for l in c["laws"]}
assert objs["hertz_mindlin"] < 0.1 and objs["linear"] > 1, objs
PY
cmp -s "$work/cal/calibrated.toml" "$work/cal/hertz_mindlin/calibrated.toml" \
  || fail "calibrated.toml is not the better law's"
grep -q 'contact_law = "hertz_mindlin"' "$work/cal/calibrated.toml" || fail "calibrated.toml lacks its law"
grep -q "better" "$work/err.txt" || fail "no comparison table on stderr"
# Each law's figure: under Hertz-Mindlin the stiffness panels are against the grains' E and nu
"$triax" plot "$work/cal/hertz_mindlin" --what calibration --out "$work/hm.svg" 2>"$work/plot.err" \
  || fail "triax plot hertz_mindlin exit $?: $(cat "$work/plot.err")"
grep -q "E against grain E" "$work/hm.svg" || fail "Hertz-Mindlin figure lacks 'E against grain E'"
"$triax" plot "$work/cal/linear" --what calibration --out "$work/lin.svg" 2>>"$work/plot.err" \
  || fail "triax plot linear exit $?: $(cat "$work/plot.err")"
grep -q "E against kn" "$work/lin.svg" || fail "linear figure lacks 'E against kn'"
# --laws with an unknown law or a law twice: exit 2 naming it
rc=0; "$triax" calibrate "${pk[@]}" --target "$work/target.csv" --out "$work/bad" --free kn \
  --laws linear,hooke -q 2>"$work/bad.err" >/dev/null || rc=$?
[ $rc -eq 2 ] && grep -q "hooke" "$work/bad.err" || fail "unknown law: exit $rc, $(cat "$work/bad.err")"
rc=0; "$triax" calibrate "${pk[@]}" --target "$work/target.csv" --out "$work/bad2" --free kn \
  --laws linear,linear -q 2>"$work/bad2.err" >/dev/null || rc=$?
[ $rc -eq 2 ] && grep -q "twice" "$work/bad2.err" || fail "law twice: exit $rc, $(cat "$work/bad2.err")"
echo "cli calibrate laws: ok"
