# triax reach: bad target tables and bad --free / --bounds exit 2 with a message naming the
# line and the column (or the key), through calibrate's readers. Nothing is simulated.
source "$(dirname "$0")/common.sh"
expect2() {  # expect2 PATTERN ARGS...
  local pat="$1"; shift
  set +e; "$triax" reach "${tiny[@]}" --out "$work/reach" "$@" >"$work/out.txt" 2>"$work/err.txt"; local code=$?; set -e
  [ "$code" -eq 2 ] || fail "exit $code (want 2) for: $* -- $(cat "$work/err.txt")"
  grep -q -- "$pat" "$work/err.txt" || fail "message lacks '$pat': $(cat "$work/err.txt")"
}
t() { printf "$2" >"$work/$1.csv"; echo "$work/$1.csv"; }
hdr='sigma3_kPa,young_modulus_MPa,poisson_ratio\n'
expect2 "missing.csv:2: the header has no column 'sigma3_kPa'" \
  --target "$(t missing '# lab\nconfining_kPa,young_modulus_MPa\n100,60\n')"
expect2 "nan.csv:2: column 3 (poisson_ratio): expected a number, got 'abc'" \
  --target "$(t nan "$hdr"'100,60,abc\n')"
expect2 "ragged.csv:3: column 3: 2 fields, but the header (line 1) has 3" \
  --target "$(t ragged "$hdr"'100,60,0.3\n200,90\n')"
expect2 "nu.csv:2: column 3 (poisson_ratio): the Poisson ratio must be in (-1, 0.5), got 0.7" \
  --target "$(t nu "$hdr"'100,60,0.7\n')"
good="$(t good "$hdr"'100,60,0.3\n')"
expect2 "unknown free parameter 'kappa'" --target "$good" --free kn,kappa
expect2 "bounds mu: 'material.mu_deg' is not a free parameter" --target "$good" --free kn --bounds mu=20:30
expect2 "bounds kn: the range 5e9:1e9 is empty" --target "$good" --free kn --bounds kn=5e9:1e9
expect2 "bounds kn: expected two numbers" --target "$good" --free kn --bounds kn=1e8:x
expect2 "free sample.porosity: the sample is read from" --target "$good" --free kn,porosity \
  --set "sample.packing_file=$src/tests/cli/data/tiny_packing_300.txt"
expect2 "samples" --target "$good" --free kn --samples -3
[ ! -e "$work/reach/journal.jsonl" ] || fail "a refused reach wrote a journal"
# --help says what the command does, its outputs and verdicts.
"$triax" reach --help >"$work/help.txt"
for text in reachable conflicting outside reach.json reach.csv --samples mpirun; do
  grep -q -- "$text" "$work/help.txt" || fail "reach --help lacks '$text'"
done
echo "cli reach bad input: ok"
