# triax sweep --checkpoint-every: a sweep killed with SIGKILL in the middle of a row is
# rerun with the same arguments; the unfinished row continues from its
# DIR/row_NNNN/checkpoint.h5 (said on stderr and in row.json) instead of starting again,
# and every row's curve.csv, summary.json and /curve are bitwise those of an uninterrupted
# `triax run`. A row whose checkpoints are damaged starts again (with a warning), never
# continues wrongly.
source "$(dirname "$0")/common.sh"
source "$(dirname "$0")/sweep_common.sh"
args=(sweep "${tiny[@]}" --table "$work/table.csv" --out "$work/s" --jobs 1 --checkpoint-every 0.02s)
kill_mid_row() {  # $1 row index: kill -9 once that row has a checkpoint and no record yet
  local row="$work/s/row_000$1"
  "$triax" "${args[@]}" >"$work/killed.out" 2>"$work/killed.err" &
  local pid=$!
  for _ in $(seq 1 6000); do [ -e "$row/checkpoint.h5" ] && break; sleep 0.005; done
  kill -9 "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  [ -e "$row/checkpoint.h5" ] || fail "row $1 wrote no checkpoint before the kill"
  [ ! -e "$row/row.json" ] || fail "the kill came after row $1 had finished"
}
record() {  # $1 row dir, $2 key
  /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])' "$1/row.json" "$2"
}
curve_of() { h5dump -d /curve "$1/results.h5" | grep -v '^HDF5'; }

kill_mid_row 1
[ -e "$work/s/row_0000/row.json" ] || fail "row 0 not done before the kill"
"$triax" "${args[@]}" >"$work/out2" 2>"$work/err2" || fail "rerun exit $?: $(cat "$work/err2")"
grep -q "3 to run (1 done before)" "$work/err2" || fail "rerun: $(head -1 "$work/err2")"
grep -q "^sweep: row 1 (.*) resumed from its checkpoint at step [1-9]" "$work/err2" \
  || fail "row 1 did not resume: $(cat "$work/err2")"
step=$(record "$work/s/row_0001" resumed_from_step)
[ "$step" -gt 0 ] || fail "row 1's row.json: resumed_from_step $step"
for k in 2 3; do
  [ "$(record "$work/s/row_000$k" resumed_from_step)" = -1 ] || fail "row $k claims a resume"
done
run_references
for k in 0 1 2 3; do same_as_run "$work/s/row_000$k" "$work/run_$k"; done
cmp -s <(curve_of "$work/s/row_0001") <(curve_of "$work/run_1") \
  || fail "row 1's results.h5 /curve differs from triax run's"
echo "row 1 resumed at step $step: curve.csv, summary.json, /curve bitwise triax run's"

# Damaged checkpoints (the last and the one before): the row starts again.
rm -rf "$work/s"
kill_mid_row 2
/usr/bin/python3 "$(dirname "$0")/damage_dataset.py" "$work"/s/row_0002/checkpoint*.h5 >/dev/null
"$triax" "${args[@]}" >"$work/out3" 2>"$work/err3" || fail "rerun after damage exit $?: $(cat "$work/err3")"
grep -q "warning: row 2 (.*checkpoint.h5.*the row starts again" "$work/err3" \
  || fail "no warning for the damaged checkpoint: $(cat "$work/err3")"
[ "$(record "$work/s/row_0002" resumed_from_step)" = -1 ] || fail "row 2 resumed from a damaged checkpoint"
same_as_run "$work/s/row_0002" "$work/run_2"
same_as_run "$work/s/row_0003" "$work/run_3"
echo "cli sweep checkpoint: ok"
