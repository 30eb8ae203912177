#!/usr/bin/env bash
# Two builds of `triax` side by side on this machine, alternating so that both see the same
# drift: `triax bench` (shear stage, shared packing, 2 threads) REPEAT times each, and the
# paper's series (labenne.toml, 100/200/300 kPa, 2 threads) once each. Prints each run and
# the ratios new/old (throughput for bench, wall time for the series), and checks that both
# give the same state hash and the same series envelope.
#   bench/compare_builds.sh OLD_TRIAX NEW_TRIAX [STEPS] [--no-series]
set -euo pipefail
old="${1:?usage: compare_builds.sh OLD_TRIAX NEW_TRIAX [STEPS] [--no-series]}"
new="${2:?usage: compare_builds.sh OLD_TRIAX NEW_TRIAX [STEPS] [--no-series]}"
steps="${3:-2000}"
series=1
[ "${4:-}" = "--no-series" ] && series=0
here="$(cd "$(dirname "$0")/.." && pwd)"
packing="$here/assets/packings/packing_10648.txt"
repeat="${REPEAT:-3}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
field() { grep -o "$1=[^ ]*" | head -1 | cut -d= -f2; }

echo "load: $(cut -d' ' -f1-3 /proc/loadavg)   cores: $(nproc)   steps: $steps   runs: $repeat each, alternating"
ratios=()
for ((k = 1; k <= repeat; ++k)); do
  o=$("$old" bench --packing "$packing" --steps "$steps" --threads 2)
  n=$("$new" bench --packing "$packing" --steps "$steps" --threads 2)
  po=$(echo "$o" | field particle_steps_per_s)
  pn=$(echo "$n" | field particle_steps_per_s)
  ho=$(echo "$o" | field state_hash)
  hn=$(echo "$n" | field state_hash)
  [ "$ho" = "$hn" ] || { echo "bench: state hash $ho (old) against $hn (new)" >&2; exit 1; }
  r=$(python3 -c "print(f'{$pn / $po:.3f}')")
  ratios+=("$r")
  printf 'bench %d: old %s, new %s particle-steps/s, new/old %s, state hash %s\n' "$k" "$po" "$pn" "$r" "$hn"
done
printf 'bench new/old: %s (median of %d)\n' \
  "$(printf '%s\n' "${ratios[@]}" | sort -n | sed -n "$(((repeat + 1) / 2))p")" "$repeat"

if [ "$series" = 1 ]; then
  for which in old new; do
    bin=$old
    [ "$which" = new ] && bin=$new
    s=$(date +%s.%N)
    "$bin" series --config "$here/assets/configs/labenne.toml" --pressures 100,200,300 -j 2 -q \
      --out "$work/$which" >/dev/null
    e=$(date +%s.%N)
    python3 -c "print(f'{$e - $s:.2f}')" >"$work/$which.t"
    echo "series $which: $(cat "$work/$which.t") s"
  done
  cmp -s "$work/old/envelope.json" "$work/new/envelope.json" ||
    diff <(grep -v wall "$work/old/envelope.json") <(grep -v wall "$work/new/envelope.json") >/dev/null ||
    { echo "series: the envelopes differ" >&2; exit 1; }
  python3 -c "print(f'series new/old wall time: {$(cat "$work/new.t") / $(cat "$work/old.t"):.3f}')"
fi
