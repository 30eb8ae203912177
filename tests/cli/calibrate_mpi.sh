# mpirun -n 2 triax calibrate: the DEM tests go to the MPI farm (rank 0 runs the calibration,
# rank 1 serves) and the result is the one of the local farm: same kn, same test count.
source "$(dirname "$0")/common.sh"
if ! command -v mpirun >/dev/null; then echo "SKIP: mpirun not found (install openmpi-bin)"; exit 0; fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
printf 'sigma3_kPa,young_modulus_MPa\n150,33.2\n200,38\n' >"$work/target.csv"
args=(calibrate --config "$src/assets/configs/quick.toml"
      --set "sample.packing_file=$src/tests/cli/data/tiny_packing_300.txt"
      --set test.axial_strain_max=0.02 --set test.snapshot_interval=0 -j 1
      --target "$work/target.csv" --free kn --refine-evaluations 3 --no-sensitivity)
timeout 300 mpirun -n 2 --oversubscribe "$triax" "${args[@]}" --out "$work/mpi" >"$work/mpi.txt" 2>"$work/mpi.err" \
  || fail "mpirun calibrate exit $?: $(tail -5 "$work/mpi.err")"
"$triax" "${args[@]}" --jobs 2 --out "$work/local" >"$work/local.txt" 2>"$work/local.err" \
  || fail "local calibrate exit $?: $(tail -5 "$work/local.err")"
/usr/bin/python3 - "$work/mpi/report.json" "$work/local/report.json" <<'PY' || fail "MPI and local calibrations differ"
import json, sys
m = json.load(open(sys.argv[1])); l = json.load(open(sys.argv[2]))
assert m["evaluator"] == "MPI, 2 ranks", m["evaluator"]
assert m["free"][0]["calibrated"] == l["free"][0]["calibrated"], (m["free"], l["free"])
assert m["runs"]["total"] == l["runs"]["total"], (m["runs"], l["runs"])
PY
echo "cli calibrate under mpirun -n 2: ok"
