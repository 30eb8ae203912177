#!/usr/bin/env bash
# Peer benchmarks (LIGGGHTS 3.8.0, YADE 2023.02a, Debian packages) on the shared packing,
# shear stage (axial walls moving), at 1 and 2 processes/threads.
#   bench/peers/run_peers.sh [STEPS]          (default 2000 steps per run)
# Environment overrides:
#   PACKING=...            packing file (default assets/packings/packing_10648.txt)
#   YADE_STEPS=N           steps for the YADE runs (default min(STEPS, 1000): YADE is
#                          ~10x slower; its per-step cost is steady, so 1000 suffice)
#   LIGGGHTS_MODELS="hooke/stiffness hooke"   normal models to run (see README.md)
#   PEERS="liggghts yade"  which codes to run
#   PAR="1 2"              process / thread counts
#   WORK=dir               where data files and logs go (default: a new /tmp/peers.* dir)
# Prints a table and one machine-readable line per run, e.g.
#   peer=liggghts model=hooke/epsd3 ranks=2 steps=2000 ms_per_step=1.41 particle_steps_per_s=7.5e+06 contacts=24000
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
STEPS="${1:-2000}"
YADE_STEPS="${YADE_STEPS:-$(( STEPS < 1000 ? STEPS : 1000 ))}"
PACKING="${PACKING:-$ROOT/assets/packings/packing_10648.txt}"
[ -f "$PACKING" ] || PACKING=/work/shared/data/packing_10648.txt
LIGGGHTS_MODELS="${LIGGGHTS_MODELS:-hooke/stiffness hooke}"
PEERS="${PEERS:-liggghts yade}"
PAR="${PAR:-1 2}"
WORK="${WORK:-$(mktemp -d /tmp/peers.XXXXXX)}"
mkdir -p "$WORK"
PACKING="$(cd "$(dirname "$PACKING")" && pwd)/$(basename "$PACKING")"

MPIRUN=(mpirun)
[ "$(id -u)" = 0 ] && MPIRUN+=(--allow-run-as-root)

echo "# run_peers: steps=$STEPS yade_steps=$YADE_STEPS packing=$PACKING work=$WORK"
echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "# load before: $(cut -d' ' -f1-3 /proc/loadavg)"

ROWS=()
MACHINE=()

run_liggghts() {   # model np
  local model="$1" np="$2" tag log
  tag="$(echo "$model" | tr / _)"
  log="$WORK/liggghts_${tag}_np${np}.log"
  local cmd=(liggghts -in "$HERE/liggghts_shear.in" -log none -var datafile pk.data
             -var matfile pk.mat.in -var steps "$STEPS" -var normal "$model")
  if [ "$np" -gt 1 ]; then cmd=("${MPIRUN[@]}" -np "$np" "${cmd[@]}"); fi
  (cd "$WORK" && "${cmd[@]}") > "$log" 2>&1 || { echo "liggghts $model np=$np FAILED, see $log"; return 0; }
  python3 - "$log" "$model" "$np" <<'PY'
import re, sys
log, model, np = sys.argv[1], sys.argv[2], int(sys.argv[3])
t = n = 0.0; contacts = '?'; natoms = None; unopt = False
for line in open(log, errors='replace'):
    m = re.match(r'Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms', line)
    if m:
        t += float(m.group(1)); n += int(m.group(3)); natoms = int(m.group(4))
    m = re.match(r'peer_result .*contacts=(\S+)', line)
    if m: contacts = m.group(1)
    if 'not located in any whitelist' in line: unopt = True
    if line.startswith('ERROR'): print('#', line.strip())
if n == 0:
    print('# no timing found in', log); sys.exit(0)
ms = 1e3 * t / n
print('ROW liggghts(%s,epsd3%s) | %d MPI rank%s | %.3f | %.3g | %s'
      % (model, ',unoptimised' if unopt else '', np, 's' if np > 1 else '', ms, natoms * n / t, contacts))
print('peer=liggghts model=%s/epsd3 optimised=%s ranks=%d steps=%d ms_per_step=%.4f '
      'particle_steps_per_s=%.4g contacts=%s'
      % (model, 'no' if unopt else 'yes', np, n, ms, natoms * n / t, contacts))
PY
}

run_yade() {   # threads
  local th="$1" log="$WORK/yade_j$1.log"
  (cd "$WORK" && yade -n -x -j"$th" "$HERE/yade_shear.py" "$PACKING" "$YADE_STEPS" 50) > "$log" 2>&1 \
    || { echo "yade -j$th FAILED, see $log"; return 0; }
  python3 - "$log" "$th" <<'PY'
import re, sys
log, th = sys.argv[1], int(sys.argv[2])
for line in open(log, errors='replace'):
    if line.startswith('peer=yade'):
        kv = dict(p.split('=', 1) for p in line.split())
        print('ROW yade(CohFrictMat+moment law) | %d thread%s | %.3f | %.3g | %s'
              % (th, 's' if th > 1 else '', float(kv['ms_per_step']),
                 float(kv['particle_steps_per_s']), kv['contacts']))
        print(line.strip())
        break
else:
    print('# no peer=yade line in', log)
PY
}

OUT="$WORK/results.txt"; : > "$OUT"
for peer in $PEERS; do
  case "$peer" in
    liggghts)
      command -v liggghts >/dev/null || { echo "# liggghts not installed (apt-get install liggghts)"; continue; }
      python3 "$HERE/packing_to_liggghts.py" "$PACKING" "$WORK/pk" > "$WORK/convert.log"
      sed 's/^/# /' "$WORK/convert.log"
      for model in $LIGGGHTS_MODELS; do
        for np in $PAR; do run_liggghts "$model" "$np" | tee -a "$OUT" | grep -v '^ROW'; done
      done ;;
    yade)
      command -v yade >/dev/null || { echo "# yade not installed (apt-get install yade)"; continue; }
      for th in $PAR; do run_yade "$th" | tee -a "$OUT" | grep -v '^ROW'; done ;;
  esac
done
echo "# load after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "| code | parallel | ms/step | particle-steps/s | contacts |"
echo "|---|---|---|---|---|"
grep '^ROW' "$OUT" | sed 's/^ROW /| /; s/$/ |/'
echo "# logs: $WORK"
