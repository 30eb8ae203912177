# Shared by the sweep tests (after common.sh): a 4-row table of the tiny sample and a
# comparison of a row's outputs with a `triax run` of the same config.
cat >"$work/table.csv" <<'CSV'
# beta x sigma3: rows 0-1 and 2-3 are series groups; all four share one sample
material.beta,test.sigma3_kpa
0.12,100
0.12,200
0,100
0,200
CSV
row_sets=("--set material.beta=0.12 --set test.sigma3_kpa=100"
          "--set material.beta=0.12 --set test.sigma3_kpa=200"
          "--set material.beta=0 --set test.sigma3_kpa=100"
          "--set material.beta=0 --set test.sigma3_kpa=200")
# same_as_run DIR/row_NNNN RUN_DIR: summary.json identical but for the wall time, curve.csv
# identical to the byte.
same_as_run() {
  diff <(grep -v '"wall_seconds"' "$1/summary.json") <(grep -v '"wall_seconds"' "$2/summary.json") \
    || fail "$1/summary.json differs from $2/summary.json"
  cmp -s "$1/curve.csv" "$2/curve.csv" || fail "$1/curve.csv differs from $2/curve.csv"
  grep -q '"status": "completed"' "$1/summary.json" || fail "$1 did not complete"
}
# The four matching runs, one after another.
run_references() {
  for k in 0 1 2 3; do
    # shellcheck disable=SC2086
    "$triax" run "${tiny[@]}" ${row_sets[$k]} --out "$work/run_$k" -q >/dev/null \
      || fail "triax run of row $k: exit $?"
  done
}
# sweep.csv without the wall seconds column (the only one that may differ between runs).
csv_without_wall() {
  /usr/bin/python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
w = rows[0].index("wall_seconds")
for r in rows:
    print(",".join(c for i, c in enumerate(r) if i != w))
PY
}
