# A killed sweep (SIGKILL, no chance to clean up) rerun with the same arguments runs only the
# rows not done; --force reruns everything.
source "$(dirname "$0")/common.sh"
source "$(dirname "$0")/sweep_common.sh"
args=(sweep "${tiny[@]}" --table "$work/table.csv" --out "$work/s" --jobs 1)
"$triax" "${args[@]}" >"$work/out1" 2>"$work/err1" &
pid=$!
for _ in $(seq 1 600); do  # until two rows are done (60 s at most)
  n=$({ find "$work/s" -name row.json 2>/dev/null || true; } | wc -l)
  [ "$n" -ge 2 ] && break
  sleep 0.1
done
kill -9 "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
n=$(find "$work/s" -name row.json | wc -l)
[ "$n" -ge 2 ] && [ "$n" -lt 4 ] || fail "the kill came at $n finished rows (want 2 or 3)"
for f in "$work"/s/row_*/row.json; do stat -c '%n %Y %i' "$f"; done >"$work/before"
"$triax" "${args[@]}" >"$work/out2" 2>"$work/err2" || fail "resumed sweep exit $?: $(cat "$work/err2")"
grep -q "$((4 - n)) to run ($n done before)" "$work/err2" || fail "resume did not skip: $(head -1 "$work/err2")"
# the finished rows' records were not rewritten
while read -r f t i; do
  [ "$(stat -c '%Y %i' "$f")" = "$t $i" ] || fail "$f was rewritten"
done <"$work/before"
run_references
for k in 0 1 2 3; do same_as_run "$work/s/row_000$k" "$work/run_$k"; done
"$triax" "${args[@]}" >"$work/out3" 2>"$work/err3" || fail "third sweep exit $?"
grep -q "0 to run (4 done before)" "$work/err3" || fail "a complete sweep reran rows"
"$triax" "${args[@]}" --force >"$work/out4" 2>"$work/err4" || fail "--force exit $?"
grep -q "4 to run (0 done before)" "$work/err4" || fail "--force did not rerun"
# a changed row config is not taken for done
sed -i 's/^0,200$/0,250/' "$work/table.csv"
"$triax" "${args[@]}" >"$work/out5" 2>"$work/err5" || fail "changed table exit $?"
grep -q "1 to run (3 done before)" "$work/err5" || fail "a changed row was taken as done: $(head -1 "$work/err5")"
echo "cli sweep resume: ok"
