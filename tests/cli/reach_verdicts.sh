# triax reach on the fixed 300-sphere packing (elastic shear only: E and nu targets): a table
# made by a known parameter set is reachable, a nu below what the alpha bounds allow is
# outside, and E at two pressures in a ratio kn alone cannot make (E falling with sigma3)
# is conflicting, each naming the other. Then calibrate: it runs the reach first, prints the
# verdicts before the search, lowers the outside target's weight (report.json "reach"),
# keeps it with --keep-weights, skips the reach with --no-reach, and reads a matching
# reach.json instead of running the design again.
source "$(dirname "$0")/common.sh"
py=/usr/bin/python3
pk=(--config "$src/assets/configs/quick.toml" --set "sample.packing_file=$src/tests/cli/data/tiny_packing_300.txt"
    --set test.axial_strain_max=0.01 --set test.snapshot_interval=0 -j 1)
# The known set: kn = 2e9, alpha = 0.2 at 100 kPa.
"$triax" run "${pk[@]}" --set material.kn_pa=2e9 --set material.alpha=0.2 --set test.sigma3_kpa=100 -q --out "$work/known" >/dev/null
read -r E NU < <($py -c "import json;s=json.load(open('$work/known/summary.json'));print(s['young_modulus_mpa'], s['poisson_ratio'])")
printf 'sigma3_kPa,young_modulus_MPa,poisson_ratio\n100,%s,%s\n200,,0.02\n' "$E" "$NU" >"$work/target.csv"
"$triax" reach "${pk[@]}" --set material.kn_pa=2e9 --target "$work/target.csv" --free alpha \
  --bounds alpha=0.1:0.4 --out "$work/r1" --jobs 2 >"$work/r1.txt" 2>"$work/r1.err" || fail "reach exit $?: $(tail -5 "$work/r1.err")"
for f in reach.json reach.csv journal.jsonl figures/reach.svg; do [ -s "$work/r1/$f" ] || fail "missing $f"; done
grep -q "phase reach" "$work/r1.err" || fail "no progress lines on stderr"
$py - "$work/r1" <<'PY' || fail "verdicts: $(cat "$work/r1/reach.json")"
import json, sys, csv
r = json.load(open(sys.argv[1] + "/reach.json"))
v = {t["label"]: t for t in r["targets"]}
print({k: (t["verdict"], t["basis"]) for k, t in v.items()})
assert v["E at 100 kPa"]["verdict"] == "reachable", v["E at 100 kPa"]
assert v["nu at 100 kPa"]["verdict"] == "reachable", v["nu at 100 kPa"]
o = v["nu at 200 kPa"]
assert o["verdict"] == "outside", o
assert o["attained_dem"][0] > 0.02 * 1.1, o  # the lowest nu attained is above the target
assert r["design"]["size"] == 8 and r["complete"], r["design"]
rows = list(csv.DictReader(open(sys.argv[1] + "/reach.csv")))
assert len(rows) == 8 * 2, len(rows)
assert all(0.1 <= float(x["material.alpha"]) <= 0.4 for x in rows)
PY
grep -q 'class="plot"' "$work/r1/figures/reach.svg" || fail "the reach figure has no plot"
for text in "σ3 = 100 kPa" "nu at 200 kPa: outside"; do
  grep -q "$text" "$work/r1/figures/reach.svg" || fail "reach figure lacks '$text'"
done
# E(300) = 0.6 E(100) with kn alone (E rises with sigma3 for every kn): each reachable, never both.
E2=$($py -c "print($E * 0.6)")
printf 'sigma3_kPa,young_modulus_MPa\n100,%s\n300,%s\n' "$E" "$E2" >"$work/ratio.csv"
"$triax" reach "${pk[@]}" --set material.alpha=0.2 --target "$work/ratio.csv" --free kn \
  --bounds kn=2e8:4e9 --samples 24 --out "$work/r2" -q --jobs 2 >"$work/r2.txt" || fail "reach ratio exit $?"
$py - "$work/r2/reach.json" <<'PY' || fail "conflict: $(cat "$work/r2/reach.json")"
import json, sys
v = {t["label"]: t for t in json.load(open(sys.argv[1]))["targets"]}
print({k: (t["verdict"], t["conflicts_with"]) for k, t in v.items()})
assert v["E at 100 kPa"]["verdict"] == "conflicting" and v["E at 100 kPa"]["conflicts_with"] == ["E at 300 kPa"]
assert v["E at 300 kPa"]["verdict"] == "conflicting" and v["E at 300 kPa"]["conflicts_with"] == ["E at 100 kPa"]
PY
# calibrate runs the reach first and lowers the outside target's weight.
cal=(calibrate "${pk[@]}" --set material.kn_pa=2e9 --target "$work/target.csv" --free kn,alpha
     --bounds kn=5e8:8e9,alpha=0.1:0.4 --refine-evaluations 2 --no-sensitivity --jobs 2)
"$triax" "${cal[@]}" --out "$work/c1" >"$work/c1.txt" 2>"$work/c1.err" || fail "calibrate exit $?: $(tail -5 "$work/c1.err")"
$py - "$work/c1.err" <<'PY' || fail "the verdicts are not printed before the search"
import sys
lines = open(sys.argv[1]).read().splitlines()
verdict = next(i for i, l in enumerate(lines) if "nu at 200 kPa" in l and "outside" in l)
search = next(i for i, l in enumerate(lines) if "phase elastic" in l)
assert verdict < search, (verdict, search)
PY
$py - "$work/c1/report.json" <<'PY' || fail "report reach: $(cat "$work/c1/report.json")"
import json, sys
r = json.load(open(sys.argv[1]))["reach"]
assert not r["read_from_file"]
w = {c["target"]: c for c in r["weight_changes"]}
c = w["nu at 200 kPa"]
assert c["weight_before"] == 1 and abs(c["weight_after"] - 1 / c["distance_tolerances"] ** 2) < 1e-12, c
assert c["distance_tolerances"] > 1
assert {v["target"]: v["verdict"] for v in r["verdicts"]}["nu at 200 kPa"] == "outside"
PY
[ -s "$work/c1/figures/reach.svg" ] || fail "calibrate wrote no reach figure"
"$triax" "${cal[@]}" --keep-weights --out "$work/c2" -q >/dev/null || fail "calibrate --keep-weights exit $?"
$py -c "
import json; c = json.load(open('$work/c2/report.json'))['reach']['weight_changes'][0]
assert c['weight_after'] == c['weight_before'] == 1 and c['lowered_to'] < 1, c" || fail "--keep-weights"
"$triax" "${cal[@]}" --no-reach --out "$work/c3" -q >/dev/null || fail "calibrate --no-reach exit $?"
$py -c "import json; assert 'reach' not in json.load(open('$work/c3/report.json'))" || fail "--no-reach ran a reach"
[ ! -e "$work/c3/reach.json" ] || fail "--no-reach wrote reach.json"
# triax reach, then calibrate in the same folder with the same arguments: reach.json is read.
"$triax" reach "${pk[@]}" --set material.kn_pa=2e9 --target "$work/target.csv" --free kn,alpha \
  --bounds kn=5e8:8e9,alpha=0.1:0.4 --out "$work/c4" -q --jobs 2 >/dev/null || fail "reach c4 exit $?"
"$triax" "${cal[@]}" --out "$work/c4" >/dev/null 2>"$work/c4.err" || fail "calibrate c4 exit $?"
grep -q "reach: read .*reach.json" "$work/c4.err" || fail "calibrate ran the reach again: $(grep reach "$work/c4.err" | head -3)"
$py -c "import json; assert json.load(open('$work/c4/report.json'))['reach']['read_from_file']" || fail "read_from_file"
echo "cli reach verdicts: ok"
