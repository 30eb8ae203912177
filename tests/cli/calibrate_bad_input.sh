# triax calibrate: bad target files and bad --free / --bounds exit 2 with a message that
# names the line and the column (or the key). Nothing is simulated.
source "$(dirname "$0")/common.sh"
expect2() {  # expect2 PATTERN ARGS...
  local pat="$1"; shift
  set +e; "$triax" calibrate "${tiny[@]}" --out "$work/cal" "$@" >"$work/out.txt" 2>"$work/err.txt"; local code=$?; set -e
  [ "$code" -eq 2 ] || fail "exit $code (want 2) for: $* -- $(cat "$work/err.txt")"
  grep -q -- "$pat" "$work/err.txt" || fail "message lacks '$pat': $(cat "$work/err.txt")"
}
t() { printf "$2" >"$work/$1.csv"; echo "$work/$1.csv"; }
hdr='sigma3_kPa,young_modulus_MPa,poisson_ratio\n'
expect2 "missing.csv:2: the header has no column 'sigma3_kPa'" \
  --target "$(t missing '# lab\nconfining_kPa,young_modulus_MPa\n100,60\n')"
expect2 "twice.csv:4: column 1 (sigma3_kPa): sigma3 = 100 kPa appears twice (first on line 2)" \
  --target "$(t twice "$hdr"'100,60,0.3\n200,90,0.3\n100,70,0.3\n')"
expect2 "negative.csv:3: column 2 (young_modulus_MPa): the Young modulus must be > 0 MPa, got -90" \
  --target "$(t negative "$hdr"'100,60,0.3\n200,-90,0.3\n')"
expect2 "nan.csv:2: column 3 (poisson_ratio): expected a number, got 'abc'" \
  --target "$(t nan "$hdr"'100,60,abc\n')"
expect2 "ragged.csv:3: column 3: 2 fields, but the header (line 1) has 3" \
  --target "$(t ragged "$hdr"'100,60,0.3\n200,90\n')"
expect2 "nu.csv:2: column 3 (poisson_ratio): the Poisson ratio must be in (-1, 0.5), got 0.7" \
  --target "$(t nu "$hdr"'100,60,0.7\n')"
expect2 "none.csv:1: the header has none of the measure columns" \
  --target "$(t none 'sigma3_kPa,initial_porosity\n100,0.37\n')"
expect2 "weight.csv:2: column 3 (weight_E): a weight must be >= 0, got -1" \
  --target "$(t weight 'sigma3_kPa,young_modulus_MPa,weight_E\n100,60,-1\n')"
good="$(t good "$hdr"'100,60,0.3\n')"
expect2 "unknown free parameter 'kappa'" --target "$good" --free kn,kappa
expect2 "bounds mu: 'material.mu_deg' is not a free parameter" --target "$good" --free kn --bounds mu=20:30
expect2 "bounds kn: the range 5e9:1e9 is empty" --target "$good" --free kn --bounds kn=5e9:1e9
expect2 "material.kn_pa = -1" --target "$good" --free kn --bounds kn=-1:1e9
expect2 "bounds kn: expected two numbers" --target "$good" --free kn --bounds kn=1e8:x
expect2 "free sample.seed: 'sample.seed' cannot be calibrated" --target "$good" --free kn,sample.seed
expect2 "free sample.count: 'sample.count' cannot be calibrated" --target "$good" --free sample.count
expect2 "bounds sample.porosity=0.2:0.45: sample.porosity = 0.2: must be in (0.3, 0.6)" --target "$good" --free porosity --bounds porosity=0.2:0.45
expect2 "free sample.porosity: the sample is read from" --target "$good" --free kn,porosity \
  --set "sample.packing_file=$src/tests/cli/data/tiny_packing_300.txt"
[ ! -e "$work/cal/journal.jsonl" ] || fail "a refused calibration wrote a journal"
echo "cli calibrate bad input: ok"
