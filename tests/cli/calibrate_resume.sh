# triax calibrate resumes from its journal: a calibration killed (SIGKILL) after some DEM
# tests and rerun with the same arguments replays the journaled tests instead of running
# them again, and ends with the same calibrated set as an uninterrupted run.
source "$(dirname "$0")/common.sh"
py=/usr/bin/python3
printf "sigma3_kPa,young_modulus_MPa,peak_friction_angle_deg\n100,40,30\n200,55,29\n" >"$work/target.csv"
args=(calibrate --config "$src/assets/configs/quick.toml"
      --set "sample.packing_file=$src/tests/cli/data/tiny_packing_300.txt"
      --set test.axial_strain_max=0.015 --set test.snapshot_interval=0 -j 1
      --target "$work/target.csv" --free kn,mu --refine-evaluations 3 --jobs 2)
"$triax" "${args[@]}" --out "$work/ref" >"$work/ref.txt" 2>"$work/ref.err" || fail "reference run: $(tail -3 "$work/ref.err")"
# The same calibration, killed once its journal holds 8 tests.
"$triax" "${args[@]}" --out "$work/res" >/dev/null 2>"$work/first.err" &
pid=$!
for _ in $(seq 1 600); do
  n=$(grep -c '"key"' "$work/res/journal.jsonl" 2>/dev/null || true)
  [ "${n:-0}" -ge 8 ] && break
  kill -0 $pid 2>/dev/null || break
  sleep 0.05
done
kill -9 $pid 2>/dev/null || fail "the calibration ended before it could be killed"
wait $pid 2>/dev/null || true
[ ! -e "$work/res/report.json" ] || fail "killed too late (report written)"
before=$(grep -c '"key"' "$work/res/journal.jsonl")
"$triax" "${args[@]}" --out "$work/res" >"$work/res.txt" 2>"$work/res.err" || fail "resumed run: $(tail -3 "$work/res.err")"
grep -q "resuming from" "$work/res.err" || fail "the rerun did not resume"
$py - "$work/ref" "$work/res" "$before" <<'PY' || fail "resume mismatch"
import json, sys, collections
ref = json.load(open(sys.argv[1] + "/report.json")); res = json.load(open(sys.argv[2] + "/report.json"))
before = int(sys.argv[3])
keys = [json.loads(l)["key"] for l in open(sys.argv[2] + "/journal.jsonl") if '"key"' in l]
dup = [k for k, c in collections.Counter(keys).items() if c > 1]
assert not dup, f"tests run twice: {dup}"
print(f"killed after {before} tests; resumed: {res['runs']['replayed_from_journal']} replayed, "
      f"{res['runs']['run_this_session']} run (verification included); reference {ref['runs']['total']} tests")
assert res["runs"]["replayed_from_journal"] == before, res["runs"]
assert res["runs"]["total"] == ref["runs"]["total"], (res["runs"], ref["runs"])
assert res["runs"]["run_this_session"] + before == ref["runs"]["run_this_session"], (res["runs"], ref["runs"])
for a, b in zip(ref["free"], res["free"]):
    assert a["calibrated"] == b["calibrated"], (a, b)
PY
cmp -s <(grep -v '^#' "$work/ref/calibrated.toml") <(grep -v '^#' "$work/res/calibrated.toml") || fail "calibrated.toml differs"
echo "cli calibrate resume: ok"
