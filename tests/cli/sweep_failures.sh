# A row that fails (a stage that cannot reach its target; a blow-up during generation) is
# recorded as failed with its error, the other rows finish; bad tables exit 2 naming the
# row and the column before anything runs.
source "$(dirname "$0")/common.sh"
cat >"$work/t.csv" <<'CSV'
test.sigma3_kpa,test.max_isotropic_steps,test.dt_s
100,400000,0
100,50,0
200,400000,0.001
200,400000,0
CSV
set +e
"$triax" sweep "${tiny[@]}" --table "$work/t.csv" --out "$work/f" --jobs 2 >"$work/out" 2>"$work/err"
code=$?
set -e
[ "$code" -eq 1 ] || fail "exit $code (want 1: some rows failed): $(cat "$work/err")"
/usr/bin/python3 - "$work/f/sweep.csv" <<'PY' || fail "sweep.csv of a sweep with failures"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [r["status"] for r in rows] == ["done", "failed", "failed", "done"], [r["status"] for r in rows]
assert "isotropic compression did not reach" in rows[1]["error"], rows[1]
assert "sample preparation failed" in rows[2]["error"], rows[2]
assert float(rows[0]["young_modulus_mpa"]) > 0 and float(rows[3]["young_modulus_mpa"]) > 0
PY
grep -q "row 1 .* FAILED" "$work/err" || fail "no FAILED line on stderr"
# A failed row is tried again by a rerun (it is not done); the done ones are not.
set +e; "$triax" sweep "${tiny[@]}" --table "$work/t.csv" --out "$work/f" --jobs 2 >/dev/null 2>"$work/err2"; set -e
grep -q "2 to run (2 done before)" "$work/err2" || fail "rerun: $(head -1 "$work/err2")"

expect2() {  # expect2 PATTERN TABLE_TEXT [suffix]
  local pat="$1" text="$2" ext="${3:-csv}"
  printf '%s\n' "$text" >"$work/bad.$ext"
  set +e; "$triax" sweep "${tiny[@]}" --table "$work/bad.$ext" --out "$work/bad_out" >"$work/o" 2>"$work/e"
  local c=$?; set -e
  [ "$c" -eq 2 ] || fail "exit $c (want 2) for table: $text -- $(cat "$work/e")"
  grep -qF -- "$pat" "$work/e" || fail "message lacks '$pat': $(cat "$work/e")"
  [ ! -e "$work/bad_out" ] || fail "a bad table created the output directory"
}
expect2 "line 1, column 2 'material.bta': unknown key 'material.bta'" $'test.sigma3_kpa,material.bta\n100,0.1'
expect2 "did you mean 'material.beta'" $'test.sigma3_kpa,material.bta\n100,0.1'
expect2 "row 1 (line 3), column 2 'material.kn_pa': material.kn_pa = -5" $'test.sigma3_kpa,material.kn_pa\n100,1e9\n200,-5'
expect2 "row 0 (line 2), column 1 'test.sigma3_kpa'" $'test.sigma3_kpa\nabc'
expect2 "row 1 (line 3): 1 value for 2 columns (column 2 'material.beta' missing)" $'test.sigma3_kpa,material.beta\n100,0.1\n200'
expect2 "row 0 (line 2): 3 values for 2 columns" $'test.sigma3_kpa,material.beta\n100,0.1,7'
expect2 "row 0 (line 2), column 2 'material.beta': empty value" $'test.sigma3_kpa,material.beta\n100,'
expect2 "column 2 'test.sigma3_kpa': key repeated" $'test.sigma3_kpa,test.sigma3_kpa\n100,100'
expect2 "row 2, column 2 'test.sigma3_kpa': test.sigma3_kpa = -300" $'material.beta = [0, 0.1]\ntest.sigma3_kpa = [100, 200, -300]' toml
expect2 "row 0 (line 2) (columns sample.r_min, sample.r_max together)" $'sample.r_min,sample.r_max\n0.1,0.05'
echo "cli sweep failures and bad tables: ok"
