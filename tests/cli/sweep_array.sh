# --task-index K (one row per scheduler task, as `sbatch --array`) then --merge: the same
# sweep.csv as one sweep (but the wall seconds); a TOML grid gives the same rows as the CSV.
source "$(dirname "$0")/common.sh"
source "$(dirname "$0")/sweep_common.sh"
"$triax" sweep "${tiny[@]}" --table "$work/table.csv" --out "$work/one" --jobs 2 -q >/dev/null \
  || fail "sweep exit $?"
for k in 3 1 0; do  # out of order, one missing at first
  "$triax" sweep "${tiny[@]}" --table "$work/table.csv" --out "$work/arr" --task-index $k -q \
    >/dev/null || fail "--task-index $k exit $?"
done
[ ! -e "$work/arr/sweep.csv" ] || fail "--task-index wrote sweep.csv"
set +e; "$triax" sweep --merge "$work/arr" >"$work/m1" 2>&1; c=$?; set -e
[ "$c" -eq 3 ] || fail "merge with a row pending: exit $c (want 3)"
grep -q '^2,0,100,pending' "$work/arr/sweep.csv" || fail "row 2 not pending: $(cat "$work/arr/sweep.csv")"
"$triax" sweep "${tiny[@]}" --table "$work/table.csv" --out "$work/arr" --task-index 2 -q >/dev/null \
  || fail "--task-index 2 exit $?"
"$triax" sweep --merge "$work/arr" >"$work/m2" || fail "merge exit $?"
diff <(csv_without_wall "$work/one/sweep.csv") <(csv_without_wall "$work/arr/sweep.csv") \
  || fail "merged sweep.csv differs from the sweep's"
# The grid form: the first key varies slowest, so it is the same four rows.
printf 'material.beta = [0.12, 0]\ntest.sigma3_kpa = [100, 200]\n' >"$work/grid.toml"
"$triax" sweep "${tiny[@]}" --table "$work/grid.toml" --out "$work/grid" --jobs 2 -q >/dev/null \
  || fail "grid sweep exit $?"
diff <(csv_without_wall "$work/one/sweep.csv") <(csv_without_wall "$work/grid/sweep.csv") \
  || fail "grid sweep.csv differs from the CSV table's"
set +e; "$triax" sweep "${tiny[@]}" --table "$work/table.csv" --out "$work/arr" --task-index 4 2>"$work/e"; c=$?; set -e
[ "$c" -eq 2 ] && grep -q "the table has 4 rows" "$work/e" || fail "--task-index 4: exit $c $(cat "$work/e")"
echo "cli sweep --task-index + --merge: ok"
