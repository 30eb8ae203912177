# The studio's Calibrate panel in scripted mode under Xvfb (issue 12).
# (1) kn alone against the E that kn = 2e9 gives on the fixed 300-sphere packing (as
#     tests/cli/calibrate_kn.sh): the panel's calibration and `triax calibrate` with the same
#     arguments write the same calibrated.toml and the same DEM tests (the path is
#     deterministic), the panel reaches "done" and Apply puts the calibrated kn into the
#     edited config (the --report JSON).
# (2) Stop pressed during a longer calibration (five parameters, E and nu at three pressures) is the
#     CLI's Ctrl-C: state stopped, exit code 3, the best so far written and not verified,
#     and "Apply best so far" puts that set into the config.
# (3) The same arguments and folder once more (what the panel's Continue does) replay the
#     stopped calibration's journal.
# (4) Measured curves as the only target (--calibrate-curves, the CLI's --target-curves):
#     the panel writes the CLI's calibrated.toml and draws the measured points.
set -euo pipefail
studio="$1"; triax="$2"; src="$3"; work="$4"
rm -rf "$work"; mkdir -p "$work"; cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
py=/usr/bin/python3
t0=$(date +%s)
pk=(--config "$src/assets/configs/quick.toml" --set "sample.packing_file=$src/tests/cli/data/tiny_packing_300.txt"
    --set test.axial_strain_max=0.02 --set test.snapshot_interval=0)
"$triax" run "${pk[@]}" -j 1 --set material.kn_pa=2e9 --set test.sigma3_kpa=150 -q --out ref >/dev/null
E=$($py -c "import json;print(json.load(open('ref/summary.json'))['young_modulus_mpa'])")
printf '# E of kn = 2e9 on the tiny packing\nsigma3_kPa,young_modulus_MPa\n150,%s\n' "$E" >target.csv

# -- (1) the same calibration from the CLI and from the panel
"$triax" calibrate "${pk[@]}" -j 1 --target target.csv --out cli --free kn --jobs 2 \
  --refine-evaluations 4 2>cli.err >cli.out || fail "triax calibrate exit $?: $(tail -5 cli.err)"
gui=(xvfb-run -a -s '-screen 0 1600x1000x24' "$studio" "${pk[@]}" --set test.threads=1
     --width 1600 --height 1000)
LP_NUM_THREADS=1 timeout 120 "${gui[@]}" --calibrate target.csv --calibrate-free kn \
  --calibrate-jobs 2 --calibrate-refine-evaluations 4 --calibrate-out panel --calibrate-apply \
  --screenshot panel.png --quit-when-done --report panel.json >panel.out 2>&1 \
  || fail "studio exit $?: $(tail -5 panel.out)"
line=$(grep "triax-studio: calibration " panel.out) || fail "no calibration line: $(cat panel.out)"
echo "$line"
for want in state=done exit=0 applied=1; do
  [[ "$line" == *" $want"* ]] || fail "want $want in: $line"
done
[ "$(stat -c %s panel.png)" -gt 50000 ] || fail "screenshot missing or blank"
cmp cli/calibrated.toml panel/calibrated.toml || fail "calibrated.toml differs: $(diff cli/calibrated.toml panel/calibrated.toml | head)"
$py - cli panel panel.json <<'PY' || fail "panel and CLI differ"
import csv, json, sys, tomllib
cli, panel, rep = sys.argv[1:4]
# the same DEM tests, in the same order, with the same results (timings aside)
def rows(d):
    return [{k: v for k, v in r.items() if k not in ("wall_s", "elapsed_s")}
            for r in csv.DictReader(open(f"{d}/calibration.csv"))]
a, b = rows(cli), rows(panel)
assert len(a) == len(b) and a == b, (len(a), len(b))
rc, rp = json.load(open(f"{cli}/report.json")), json.load(open(f"{panel}/report.json"))
assert rc["free"] == rp["free"], (rc["free"], rp["free"])
assert rc["verification"]["per_target"] == rp["verification"]["per_target"]
kn = tomllib.load(open(f"{panel}/calibrated.toml", "rb"))["material"]["kn_pa"]
assert abs(kn / 2e9 - 1) < 0.03, kn
# the panel's own numbers and Apply (the --report JSON)
c = json.load(open(rep))["calibration"]
assert c["state"] == "done" and c["exit_code"] == 0 and c["verified"], c
assert c["calibrated"]["material.kn_pa"] == kn, (c["calibrated"], kn)
assert c["applied"] and c["edit"]["material.kn_pa"] == kn, c
assert c["before_apply"]["material.kn_pa"] == 9.6e8, c  # quick.toml's, changed by Apply
assert c["tests"] == len(b), (c["tests"], len(b))
print(f"panel = CLI: kn = {kn:.6g}, {len(b)} DEM tests; applied {c['before_apply']} -> {c['edit']}")
PY

# -- (2) Stop during a longer calibration
# E and nu of the Labenne table: the elastic candidates decide, the first ones come early.
printf 'sigma3_kPa,young_modulus_MPa,poisson_ratio\n100,63.9,0.28\n200,95.6,0.27\n300,120.3,0.38\n' >elastic.csv
LP_NUM_THREADS=1 timeout 120 "${gui[@]}" --calibrate elastic.csv \
  --calibrate-jobs 2 --calibrate-out stopped --calibrate-stop-after 4 --calibrate-apply \
  --screenshot stopped.png --quit-when-done --report stopped.json >stopped.out 2>&1 \
  || fail "studio (stop) exit $?: $(tail -5 stopped.out)"
line=$(grep "triax-studio: calibration " stopped.out) || fail "no calibration line: $(cat stopped.out)"
echo "$line"
for want in state=stopped exit=3; do
  [[ "$line" == *" $want"* ]] || fail "want $want in: $line"
done
$py - stopped stopped.json <<'PY' || fail "stopped calibration"
import json, os, sys, tomllib
d, rep = sys.argv[1:3]
c = json.load(open(rep))["calibration"]
assert c["state"] == "stopped" and c["exit_code"] == 3 and not c["verified"], c
if c["best_candidate"] < 0:  # stopped before any candidate completed: nothing to write
    print("stopped before the first candidate"); sys.exit(0)
r = json.load(open(f"{d}/report.json"))
assert r["stopped_by"] == "interrupted", r["stopped_by"]
assert "per_target" not in r["verification"], r["verification"]
assert not os.path.exists(f"{d}/verification/envelope.json")
m = tomllib.load(open(f"{d}/calibrated.toml", "rb"))["material"]
for k, v in c["calibrated"].items():
    assert m[k.split(".")[1]] == v, (k, v, m)
    assert c["edit"][k] == v, (k, c["edit"])  # Apply: the best so far
assert c["applied"], c
print(f"stopped after {c['candidates']} candidates, {c['tests']} DEM tests: {c['calibrated']}")
PY
# -- (3) the same arguments and folder again (the panel's Continue): the journal replays
LP_NUM_THREADS=1 timeout 120 "${gui[@]}" --calibrate elastic.csv \
  --calibrate-jobs 2 --calibrate-out stopped --calibrate-stop-after 4 \
  --quit-when-done --report again.json >again.out 2>&1 || fail "studio (again) exit $?: $(tail -5 again.out)"
grep "triax-studio: calibration " again.out
$py - stopped stopped.json again.json <<'PY' || fail "continued calibration"
import json, sys
d, first, again = sys.argv[1:4]
a, b = json.load(open(first))["calibration"], json.load(open(again))["calibration"]
r = json.load(open(f"{d}/report.json"))
if a["best_candidate"] >= 0:
    assert r["runs"]["replayed_from_journal"] > 0, r["runs"]
    assert b["tests"] >= a["tests"], (a["tests"], b["tests"])
print(f"continued: {r['runs']['replayed_from_journal']} tests replayed from the journal, "
      f"{r['runs']['run_this_session']} run; {b['candidates']} candidates")
PY
# -- (4) measured curves as the target: q and epsv of kn = 2e9 to 1 % axial strain
$py - ref/curve.csv curves.csv <<'PY'
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if float(r["eps1"]) <= 0.0101]
with open(sys.argv[2], "w") as f:
    f.write("sigma3_kPa,axial_strain,deviator_kPa,volumetric_strain\n")
    f.writelines(f"150,{r['eps1']},{r['q_kpa']},{r['epsv']}\n" for r in rows)
PY
"$triax" calibrate "${pk[@]}" -j 1 --target-curves curves.csv --out cli_curves --free kn --jobs 2 \
  --refine-evaluations 4 --no-sensitivity 2>cli_curves.err >/dev/null || fail "triax calibrate --target-curves exit $?"
LP_NUM_THREADS=1 timeout 120 "${gui[@]}" --calibrate-curves curves.csv --calibrate-free kn \
  --calibrate-jobs 2 --calibrate-refine-evaluations 4 --calibrate-no-sensitivity \
  --calibrate-out panel_curves --screenshot curves.png --quit-when-done >curves.out 2>&1 \
  || fail "studio (curves) exit $?: $(tail -5 curves.out)"
grep -q "state=done exit=0" curves.out || fail "curves: $(grep calibration curves.out)"
cmp cli_curves/calibrated.toml panel_curves/calibrated.toml \
  || fail "curves: calibrated.toml differs: $(diff cli_curves/calibrated.toml panel_curves/calibrated.toml | head)"
s=$(( $(date +%s) - t0 ))
echo "studio calibrate panel: ok in ${s} s"
[ "$s" -lt 90 ] || fail "took ${s} s (limit 90 s)"
