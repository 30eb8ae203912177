#!/usr/bin/env bash
# The performance table of issue 6 in one run on this machine (ratios are what count: run it
# on a quiet machine, `uptime` load well below the core count).
#   [REPEAT=3] bench/run_all.sh [STEPS]          (default 2000; each triax row: median of REPEAT runs)
# Prints: triax bench at 1 and 2 threads on the shared packing (shear stage, dt = 1e-4 s),
# the packing tiled 5 x 5 x 4 (1,064,800 spheres) at 1 and 2 threads, the render benchmark,
# and (if installed) the peers.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
steps="${1:-2000}"
triax="$here/build/bin/triax"
packing="$here/assets/packings/packing_10648.txt"
[ -x "$triax" ] || { echo "bench: build first (make build)" >&2; exit 2; }
[ -f "$packing" ] || { echo "bench: packing not found at $packing" >&2; exit 2; }

field() { grep -o "$1=[^ ]*" | head -1 | cut -d= -f2; }
row() {  # label, bench output
  printf '%-38s %10s %14s %10s %8s %9s\n' "$1" "$(echo "$2" | field ms_per_step)" \
    "$(echo "$2" | field particle_steps_per_s)" "$(echo "$2" | field contacts)" \
    "$(echo "$2" | field bytes_per_particle)" "$(echo "$2" | field peak_rss_mb)"
}
# The machine is shared: each triax row is the median (by particle-steps/s) of REPEAT runs.
repeat="${REPEAT:-3}"
pick_median() {  # bench outputs...; prints the median one (by particle-steps/s)
  python3 - "$@" <<'PY'
import re, sys
runs = sorted(sys.argv[1:], key=lambda s: float(re.search(r"particle_steps_per_s=([0-9.e+-]+)", s).group(1)))
print(runs[len(runs) // 2])
PY
}
median() {  # bench arguments...; prints the median run's output
  local outs=() k
  for ((k = 0; k < repeat; ++k)); do outs+=("$("$triax" bench "$@")"); done
  pick_median "${outs[@]}"
}
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)   cores: $(nproc)   steps: $steps   median of $repeat runs"
printf '%-38s %10s %14s %10s %8s %9s\n' "run" "ms/step" "part-steps/s" "contacts" "B/part" "RSS MB"
t0=$(median --packing "$packing" --steps "$steps" --threads 1 --isa baseline)
row "triax 10,648, 1 thr, SSE2 build" "$t0"
t1=$(median --packing "$packing" --steps "$steps" --threads 1)
row "triax 10,648, 1 thread ($(echo "$t1" | field isa))" "$t1"
t2=$(median --packing "$packing" --steps "$steps" --threads 2)
row "triax 10,648, 2 threads ($(echo "$t2" | field isa))" "$t2"
# Scaling at equal state: the tiled sample runs few steps (its contacts per sphere are those
# of the packing, ~2.3), so the 10,648 reference runs the same steps from the same start
# (after 2000 steps of shear it has lost a quarter of its contacts, and work with them).
# The small and the large runs alternate, so that both see the same state of the machine.
bigsteps=$((steps / 40 > 20 ? steps / 40 : 20))
small1=() small2=() large1=() large2=()
for ((k = 0; k < repeat; ++k)); do
  small1+=("$("$triax" bench --packing "$packing" --steps "$bigsteps" --warmup 10 --threads 1)")
  large1+=("$("$triax" bench --packing "$packing" --steps "$bigsteps" --warmup 10 --threads 1 --tile 5,5,4)")
  small2+=("$("$triax" bench --packing "$packing" --steps "$bigsteps" --warmup 10 --threads 2)")
  large2+=("$("$triax" bench --packing "$packing" --steps "$bigsteps" --warmup 10 --threads 2 --tile 5,5,4)")
done
s1=$(pick_median "${small1[@]}")
row "triax 10,648, 1 thr, $bigsteps steps" "$s1"
s2=$(pick_median "${small2[@]}")
row "triax 10,648, 2 thr, $bigsteps steps" "$s2"
big1=$(pick_median "${large1[@]}")
row "triax 1,064,800 (tile 5,5,4), 1 thr" "$big1"
big=$(pick_median "${large2[@]}")
row "triax 1,064,800 (tile 5,5,4), 2 thr" "$big"
echo "$t2" | grep -E "ms_per_step" | sed 's/^/  split (2 threads): /'
echo "$big" | grep -E "ms_per_step" | sed 's/^/  split (1.06 M, 2 threads): /'
echo "$big" | grep -E "memory_bytes" | sed 's/^/  1.06 M: /'
python3 - "$s1" "$big1" "$s2" "$big" <<'PY'
import re, sys
def f(s, k): return float(re.search(k + r"=([0-9.e+-]+)", s).group(1))
for t, (small, big) in ((1, sys.argv[1:3]), (2, sys.argv[3:5])):
    r = f(big, "particle_steps_per_s") / f(small, "particle_steps_per_s")
    print(f"  scaling, {t} thread(s): 1.06 M keeps {100 * r:.0f} % of the per-particle throughput"
          f" of 10,648 over the same steps")
PY
if [ -x "$here/build/bin/triax-render-bench" ]; then
  echo "render (OSMesa, 1280x720, LP_NUM_THREADS=2):"
  LP_NUM_THREADS=2 "$here/build/bin/triax-render-bench" --packing "$packing" | sed 's/^/  /'
fi
if command -v liggghts >/dev/null 2>&1 && [ -x "$here/bench/peers/run_peers.sh" ]; then
  echo "peers:"
  bash "$here/bench/peers/run_peers.sh" "$steps" | sed 's/^/  /'
fi
