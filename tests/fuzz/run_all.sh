#!/usr/bin/env bash
# Runs every fuzz target of BUILD ($1) (or only the NAMEs after SECONDS) for SECONDS ($2)
# each, one at a time, from its seed corpus tests/fuzz/corpus/NAME/ (read only) plus
# BUILD/corpus/NAME/ (what it finds);
# crashes land in BUILD/artifacts/. Prints executions, corpus size and findings per
# target; exits 1 if any target found something.
# FUZZ_TIMEOUT (s, default 20) is the hang limit of one input: raise it on a loaded machine,
# where a starved process can pass 20 s on an input it runs in milliseconds.
set -uo pipefail
build="$1"; seconds="${2:-60}"; shift 2 || shift $#
only=" $* "
src="$(cd "$(dirname "$0")" && pwd)"
mkdir -p "$build/artifacts"
export LSAN_OPTIONS="suppressions=$src/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
status=0
printf '%-16s %12s %10s %8s %s\n' target executions exec/s corpus findings
for seeds in "$src"/corpus/*/; do
  name=$(basename "$seeds")
  [ "$only" = "  " ] || [[ "$only" == *" $name "* ]] || continue
  bin="$build/bin/fuzz_$name"
  [ -x "$bin" ] || { echo "fuzz_$name: not built"; status=1; continue; }
  mkdir -p "$build/corpus/$name"
  log="$build/fuzz_$name.log"
  before=$(ls "$build/artifacts" | grep -c "^$name-" || true)
  "$bin" -max_total_time="$seconds" -print_final_stats=1 -timeout="${FUZZ_TIMEOUT:-20}" \
    -report_slow_units="${FUZZ_TIMEOUT:-20}" -rss_limit_mb=2048 \
    -artifact_prefix="$build/artifacts/$name-" "$build/corpus/$name" "$seeds" >"$log" 2>&1
  rc=$?
  after=$(ls "$build/artifacts" | grep -c "^$name-" || true)
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$')
  speed=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$')
  corpus=$(ls "$build/corpus/$name" | wc -l)
  findings=$((after - before))
  printf '%-16s %12s %10s %8s %s\n' "fuzz_$name" "${execs:-?}" "${speed:-?}" "$corpus" \
    "$findings$([ $rc -ne 0 ] && echo " (exit $rc, see $log)")"
  [ $rc -eq 0 ] && [ $findings -eq 0 ] || status=1
done
exit $status
