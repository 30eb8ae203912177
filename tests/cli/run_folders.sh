# Every run folder holds the same file set, written by one writer (app/session/
# run_directory.hpp): `triax run`, a 2-row `triax sweep` (local, and under mpirun), a
# `triax series`, the studio's Save results and Save state (scripted, under Xvfb), and
# `triax resume` of the saved state. Each folder has results.h5, results.xdmf, curve.csv and
# summary.json (plus row.json for a sweep row, checkpoint.h5 where a state was saved) and
# nothing else, and each results.xdmf opens in ParaView (pvpython) with as many time steps
# as results.h5 has snapshots.
#   $1 triax, $2 source dir, $3 scratch dir, $4 triax-studio (optional: that part skipped)
source "$(dirname "$0")/common.sh"
studio="${4:-}"
core="curve.csv results.h5 results.xdmf summary.json"
# has_files DIR EXTRA...: DIR holds exactly the core files and the extras.
has_files() {
  local dir="$1"; shift
  local want got
  want=$(printf '%s\n' $core "$@" | sort | tr '\n' ' ')
  got=$(find "$dir" -maxdepth 1 -type f -printf '%f\n' | sort | tr '\n' ' ')
  [ "$got" = "$want" ] || fail "$dir holds: $got; want: $want"
  for f in $core; do [ -s "$dir/$f" ] || fail "$dir/$f is empty"; done
}
folders=()  # every folder checked, for the ParaView pass

# 1. triax run
"$triax" run "${tiny[@]}" --out "$work/run" -q >"$work/run.out" || fail "triax run exit $?"
has_files "$work/run"; folders+=("$work/run")

# 2. a 2-row sweep, local and under mpirun
cat >"$work/table.csv" <<'CSV'
test.sigma3_kpa
100
200
CSV
"$triax" sweep "${tiny[@]}" --table "$work/table.csv" --out "$work/sweep" --jobs 2 \
  >"$work/sweep.out" 2>"$work/sweep.err" || fail "sweep exit $?: $(cat "$work/sweep.err")"
for k in 0 1; do has_files "$work/sweep/row_000$k" row.json; folders+=("$work/sweep/row_000$k"); done
if [ -n "${TRIAX_TEST_NO_MPIRUN:-}" ]; then
  echo "SKIP: the MPI sweep (a sanitizer build: mpirun is tested in the Release build)"
elif command -v mpirun >/dev/null; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
  timeout 300 mpirun -n 2 --oversubscribe "$triax" sweep "${tiny[@]}" --table "$work/table.csv" \
    --out "$work/sweep_mpi" >"$work/mpi.out" 2>"$work/mpi.err" \
    || fail "mpirun sweep exit $?: $(cat "$work/mpi.err")"
  grep -q "MPI, 2 ranks" "$work/mpi.err" || fail "not the MPI farm: $(cat "$work/mpi.err")"
  for k in 0 1; do
    has_files "$work/sweep_mpi/row_000$k" row.json; folders+=("$work/sweep_mpi/row_000$k")
  done
else
  echo "SKIP: mpirun not found (install openmpi-bin): the MPI sweep's folders not checked"
fi

# 3. a series of two pressures
"$triax" series "${tiny[@]}" --pressures 100,200 --out "$work/series" -q >"$work/series.out" \
  || fail "series exit $?"
for p in 100 200; do has_files "$work/series/sigma3_${p}kPa"; folders+=("$work/series/sigma3_${p}kPa"); done

# 4. the studio: Save state at eps1 = 1 %, then Save results of the finished run
if [ -n "$studio" ] && command -v xvfb-run >/dev/null; then
  cat >"$work/save.script" <<EOF
wait-state finished 120
wait-saved
save-results $work/studio_results
quit
EOF
  studio_cfg=("${tiny[@]:0:${#tiny[@]}-2}" --set test.threads=1)  # tiny without -j 1
  LP_NUM_THREADS=1 timeout 120 xvfb-run -a -s '-screen 0 1280x800x24' "$studio" "${studio_cfg[@]}" \
    --autorun --save-state-at-strain 0.01 --save-dir "$work/studio_state" \
    --script "$work/save.script" --report "$work/studio.json" >"$work/studio.out" 2>&1 \
    || fail "studio exit $?: $(cat "$work/studio.out")"
  has_files "$work/studio_results"; folders+=("$work/studio_results")
  cmp -s "$work/studio_results/curve.csv" "$work/run/curve.csv" \
    || fail "Save results' curve.csv is not triax run's"
  has_files "$work/studio_state" checkpoint.h5; folders+=("$work/studio_state")
  # 5. triax resume of (a copy of) the saved state: the folder of the whole run
  cp -r "$work/studio_state" "$work/resumed"
  "$triax" resume "$work/resumed" -j 1 -q >"$work/resume.out" 2>"$work/resume.err" \
    || fail "triax resume exit $?: $(cat "$work/resume.err")"
  has_files "$work/resumed" checkpoint.h5; folders+=("$work/resumed")
  cmp -s "$work/resumed/curve.csv" "$work/studio_results/curve.csv" \
    || fail "the resumed run's curve.csv is not the studio run's"
else
  echo "SKIP: no triax-studio or xvfb-run: the studio's Save results / Save state not checked"
fi

# Every results.xdmf opens in ParaView with results.h5's snapshots and the 300 spheres.
if command -v pvpython >/dev/null; then
  checks=()
  for d in "${folders[@]}"; do
    n=$(/usr/bin/python3 -c 'import h5py,sys; print(len(h5py.File(sys.argv[1])["snapshots"]))' \
      "$d/results.h5")
    [ "$n" -ge 2 ] || fail "$d/results.h5 has $n snapshots"
    checks+=("$d/results.xdmf" "$n" 300)
  done
  pvpython "$(dirname "$0")/check_xdmf_each.py" "$src/tests/plots/check_xdmf.py" "${checks[@]}" \
    >"$work/pv" 2>&1 || fail "pvpython: $(grep FAIL "$work/pv" || tail -5 "$work/pv")"
  ok=$(grep -c "^xdmf: ok" "$work/pv" || true)
  [ "$ok" = "${#folders[@]}" ] || fail "ParaView opened $ok of ${#folders[@]} results.xdmf"
  echo "ParaView opened ${#folders[@]} results.xdmf"
else
  echo "SKIP: pvpython not installed (Debian python3-paraview): results.xdmf not opened"
fi
echo "run folders: ok (${#folders[@]} folders, each: $core + its extras)"
