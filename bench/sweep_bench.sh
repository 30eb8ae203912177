#!/usr/bin/env bash
# Throughput of `triax sweep` (issue 11), not a timed test: a 12-row sweep of quick.toml
# variants (material.beta 0, 0.04, 0.08, 0.12 x test.sigma3_kpa 100, 200, 300, sheared to
# STRAIN) with 1 engine thread per row, four ways:
#   runs     the 12 rows as 12 `triax run`s one after another (each generates its sample)
#   jobs1    `triax sweep --jobs 1` (one after another, the sample prepared once)
#   jobs2    `triax sweep --jobs 2`
#   mpi2     `mpirun -n 2 triax sweep` (if mpirun is installed)
# Prints wall seconds, the throughput ratio against `runs` and against `jobs1`, and the
# scheduling overhead: wall - (busiest worker's sum of row walls), i.e. start-up, table
# checks, dispatch gaps and writing sweep.csv/h5, as a % of the work (sum of row walls).
# The machine is shared: ratios only mean something on a quiet machine (see the load line).
#   bench/sweep_bench.sh [STRAIN]     (default 0.02)
#   BENCH_SET="sample.count=300 sample.porosity=0.45" bench/sweep_bench.sh 0.01   (a quick try)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
strain="${1:-0.02}"
triax="$here/build/bin/triax"
cfg="$here/assets/configs/quick.toml"
[ -x "$triax" ] || { echo "bench: build first (make build)" >&2; exit 2; }
work="$(mktemp -d /tmp/sweep_bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT
printf 'material.beta = [0, 0.04, 0.08, 0.12]\ntest.sigma3_kpa = [100, 200, 300]\n' >"$work/grid.toml"
base=(--config "$cfg" --set "test.axial_strain_max=$strain" --set test.snapshot_interval=0 -j 1)
for s in ${BENCH_SET:-}; do base+=(--set "$s"); done  # e.g. a smaller sample to try the script
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
now() { date +%s%N; }  # ns
secs() { printf "%d.%09d" $(($1 / 1000000000)) $(($1 % 1000000000)); }
echo "sweep_bench: $(nproc) cores, load before: $(cut -d' ' -f1-3 /proc/loadavg), strain $strain"

t0=$(now)
for beta in 0 0.04 0.08 0.12; do
  for s3 in 100 200 300; do
    "$triax" run "${base[@]}" --set "material.beta=$beta" --set "test.sigma3_kpa=$s3" \
      --out "$work/runs/b${beta}_s$s3" -q >/dev/null
  done
done
t_runs=$(secs $(($(now) - t0)))

sweep() {  # name, launcher...
  local name="$1"; shift
  local t0; t0=$(now)
  "$@" "$triax" sweep "${base[@]}" --table "$work/grid.toml" --out "$work/$name" -q \
    ${JOBS:+--jobs $JOBS} >"$work/$name.out"
  secs $(($(now) - t0)) >"$work/$name.wall"
}
JOBS=1 sweep jobs1
JOBS=2 sweep jobs2
if command -v mpirun >/dev/null; then sweep mpi2 mpirun -n 2; fi
echo "sweep_bench: load after: $(cut -d' ' -f1-3 /proc/loadavg)"

/usr/bin/python3 - "$work" "$t_runs" <<'PY'
import json, os, sys, glob
work, t_runs = sys.argv[1], float(sys.argv[2])
def stats(name):
    walls, per_worker = 0.0, {}
    for f in sorted(glob.glob(f"{work}/{name}/row_*/row.json")):
        r = json.load(open(f))
        assert r["status"] == "done", (f, r["error"])
        walls += r["wall_seconds"]
        per_worker[r["worker"]] = per_worker.get(r["worker"], 0.0) + r["wall_seconds"]
    return walls, max(per_worker.values()), len(per_worker)
runs_work = 0.0
for f in glob.glob(f"{work}/runs/*/summary.json"):
    runs_work += json.load(open(f))["wall_seconds"]
t1 = float(open(f"{work}/jobs1.wall").read())
print(f"{'mode':<22} {'wall s':>8} {'work s':>8} {'workers':>7} {'x runs':>7} {'x jobs1':>8} "
      f"{'overhead s':>10} {'overhead %':>10} {'farm s':>8} {'farm %':>8}")
print(f"{'12 x triax run':<22} {t_runs:8.1f} {runs_work:8.1f} {1:7d} {1.0:7.2f} {t1 / t_runs:8.2f} "
      f"{'':>10} {'':>10}")
for name, label in (("jobs1", "sweep --jobs 1"), ("jobs2", "sweep --jobs 2"),
                    ("mpi2", "mpirun -n 2 sweep")):
    if not os.path.exists(f"{work}/{name}.wall"):
        continue
    wall = float(open(f"{work}/{name}.wall").read())
    # the farm's own wall (rows handed out to the last result), from the sweep's last line
    farm = float(open(f"{work}/{name}.out").read().rsplit("pending; ", 1)[1].split(" s ")[0])
    work_s, busiest, n = stats(name)
    over, in_farm = wall - busiest, farm - busiest
    print(f"{label:<22} {wall:8.1f} {work_s:8.1f} {n:7d} {t_runs / wall:7.2f} {t1 / wall:8.2f} "
          f"{over:10.2f} {100 * over / work_s:10.2f} {in_farm:8.2f} {100 * in_farm / work_s:8.2f}")
print("work: sum of the rows' wall seconds (runs: the tests' own time, without process start);")
print("x runs / x jobs1: throughput against the 12 runs / against sweep --jobs 1 (same wall);")
print("overhead: wall - the busiest worker's sum of row walls, as % of the work; farm: the same")
print("  inside the farm (from the first row handed out to the last result: no process start,")
print("  MPI start-up, table checks or sweep.csv/h5).")
PY
