# mpirun -n 3 triax sweep: rows handed to three ranks give the same bits as `triax run`.
source "$(dirname "$0")/common.sh"
source "$(dirname "$0")/sweep_common.sh"
if ! command -v mpirun >/dev/null; then echo "SKIP: mpirun not found (install openmpi-bin)"; exit 0; fi
if ! "$triax" sweep --help | grep -q "mpirun"; then fail "sweep --help does not mention mpirun"; fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
timeout 300 mpirun -n 3 --oversubscribe "$triax" sweep "${tiny[@]}" --table "$work/table.csv" \
  --out "$work/m" >"$work/stdout" 2>"$work/stderr" || fail "mpirun sweep exit $?: $(cat "$work/stderr")"
grep -q "MPI, 3 ranks" "$work/stderr" || fail "not the MPI farm: $(cat "$work/stderr")"
run_references
for k in 0 1 2 3; do same_as_run "$work/m/row_000$k" "$work/run_$k"; done
# the rows were spread over more than one rank
/usr/bin/python3 - "$work/m" <<'PY' || fail "rows not spread over the ranks"
import json, sys
w = {json.load(open(f"{sys.argv[1]}/row_{k:04d}/row.json"))["worker"] for k in range(4)}
assert len(w) >= 2, w
PY
echo "cli sweep under mpirun -n 3: ok"
