# triax reach resumes from its journal: a reach killed (SIGKILL) once its journal holds some
# DEM tests and rerun with the same arguments runs no finished test again (every journal
# key once), replays exactly the tests it had, and gives the verdicts of an uninterrupted
# reach; under mpirun, the local reach's tests.
source "$(dirname "$0")/common.sh"
py=/usr/bin/python3
printf "sigma3_kPa,young_modulus_MPa,poisson_ratio\n100,50,0.35\n300,80,0.3\n" >"$work/target.csv"
args=(reach --config "$src/assets/configs/quick.toml"
      --set "sample.packing_file=$src/tests/cli/data/tiny_packing_300.txt"
      --set test.axial_strain_max=0.01 --set test.snapshot_interval=0 -j 1
      --target "$work/target.csv" --free kn,alpha --samples 20 --jobs 2)
"$triax" "${args[@]}" --out "$work/ref" >/dev/null 2>"$work/ref.err" || fail "reference reach: $(tail -3 "$work/ref.err")"
"$triax" "${args[@]}" --out "$work/res" >/dev/null 2>"$work/first.err" &
pid=$!
for _ in $(seq 1 600); do
  n=$(grep -c '"key"' "$work/res/journal.jsonl" 2>/dev/null || true)
  [ "${n:-0}" -ge 10 ] && break
  kill -0 $pid 2>/dev/null || break
  sleep 0.05
done
kill -9 $pid 2>/dev/null || fail "the reach ended before it could be killed"
wait $pid 2>/dev/null || true
[ ! -e "$work/res/reach.json" ] || fail "killed too late (reach.json written)"
before=$(grep -c '"key"' "$work/res/journal.jsonl")
"$triax" "${args[@]}" --out "$work/res" >"$work/res.txt" 2>"$work/res.err" || fail "resumed reach: $(tail -3 "$work/res.err")"
grep -q "resuming from" "$work/res.err" || fail "the rerun did not resume"
$py - "$work/ref" "$work/res" "$before" <<'PY' || fail "resume mismatch"
import json, sys, collections
ref = json.load(open(sys.argv[1] + "/reach.json")); res = json.load(open(sys.argv[2] + "/reach.json"))
before = int(sys.argv[3])
keys = [json.loads(l)["key"] for l in open(sys.argv[2] + "/journal.jsonl") if '"key"' in l]
dup = [k for k, c in collections.Counter(keys).items() if c > 1]
assert not dup, f"tests run twice: {dup}"
print(f"killed after {before} tests; resumed: {res['runs']}; reference {ref['runs']}")
assert res["runs"]["replayed_from_journal"] == before, res["runs"]
assert res["runs"]["run_this_session"] + before == ref["runs"]["run_this_session"] == 40, (res["runs"], ref["runs"])
assert res["complete"] and res["identity"] == ref["identity"]
for a, b in zip(ref["targets"], res["targets"]):
    assert (a["verdict"], a["conflicts_with"], a["nearest_dem"]["candidate"]) == \
           (b["verdict"], b["conflicts_with"], b["nearest_dem"]["candidate"]), (a, b)
PY
# Under mpirun the tests go to the MPI ranks, with the local farm's results.
if command -v mpirun >/dev/null && [ -z "${TRIAX_TEST_NO_MPIRUN:-}" ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
  timeout 300 mpirun -n 3 --oversubscribe "$triax" "${args[@]}" --out "$work/mpi" >/dev/null 2>"$work/mpi.err" \
    || fail "mpirun reach exit $?: $(tail -5 "$work/mpi.err")"
  grep -q "evaluator: MPI, 3 ranks" "$work/mpi.err" || fail "not on the MPI farm: $(grep evaluator "$work/mpi.err")"
  cmp -s <(cut -d, -f1-4,6- "$work/ref/reach.csv") <(cut -d, -f1-4,6- "$work/mpi/reach.csv") \
    || fail "mpirun reach.csv differs from the local one"
fi
echo "cli reach resume: ok"
