# Bad input: exit code 2 and a message that names the key, the value and the range.
source "$(dirname "$0")/common.sh"
expect2() {  # expect2 PATTERN ARGS...
  local pat="$1"; shift
  set +e; "$triax" "$@" >"$work/out.txt" 2>"$work/err.txt"; local code=$?; set -e
  [ "$code" -eq 2 ] || fail "exit $code (want 2) for: $* -- $(cat "$work/err.txt")"
  grep -q -- "$pat" "$work/err.txt" || fail "message lacks '$pat': $(cat "$work/err.txt")"
}
expect2 "did you mean 'material.kn_pa'" run --set material.kn=1e9 --out "$work/a"
expect2 "material.kn_pa = -5" run --set material.kn_pa=-5 --out "$work/a"
expect2 "sample.porosity" run --set sample.porosity=0.7 --out "$work/a"
expect2 "sample.r_max" run --set sample.r_min=0.2 --out "$work/a"
expect2 "expected a number" run --set test.sigma3_kpa=abc --out "$work/a"
expect2 'material.contact_law = "hertz": must be "linear" or "hertz_mindlin"' run --set material.contact_law=hertz --out "$work/a"
expect2 "material.poisson = 0.7: must be in \[0, 0.5\]" run --set material.contact_law=hertz_mindlin --set material.poisson=0.7 --out "$work/a"
printf 'box 0 1 0 1 0 1\n0.5 0.5 0.5 0.1\n0.2 x 0.2 0.1\n' >"$work/bad.txt"
expect2 ":3:" run --set "sample.packing_file=$work/bad.txt" --out "$work/a"
expect2 "bad.txt:3:" bench --packing "$work/bad.txt"
for tile in 0 21 5,4 5,0,4 5,5,4, x; do
  expect2 "expected N or NX,NY,NZ with each in 1..20, got '$tile'" bench --packing "$work/bad.txt" --tile "$tile"
done
echo "cli bad input: ok"
