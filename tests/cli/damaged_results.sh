# A results.h5 with bytes changed in the middle (the issue's experiment: 50 random bytes,
# several tries) is refused by `triax render` with exit 2 and the damaged dataset or
# block named; nothing is drawn. The intact file renders.
source "$(dirname "$0")/common.sh"
"$triax" run "${tiny[@]}" --out "$work/run" -q >/dev/null || fail "run exit $?"
r="$work/run/results.h5"
size=$(stat -c %s "$r")
"$triax" render "$r" --out "$work/ok" --every 100 --width 64 --height 64 >/dev/null 2>&1 \
  || fail "the intact file does not render"
for seed in 1 2 3 4 5 6; do
  RANDOM=$seed
  cp "$r" "$work/bad.h5"
  for _ in $(seq 1 50); do
    at=$((size / 4 + (RANDOM * 32768 + RANDOM) % (size / 2)))
    printf "\\x$(printf %02x $((RANDOM % 256)))" | dd of="$work/bad.h5" bs=1 seek=$at conv=notrunc status=none
  done
  rm -rf "$work/frames"
  rc=0
  "$triax" render "$work/bad.h5" --out "$work/frames" --width 64 --height 64 >"$work/out" 2>"$work/err" || rc=$?
  [ $rc -eq 2 ] || fail "seed $seed: render exit $rc on a damaged file, expected 2: $(cat "$work/err")"
  grep -q "bad.h5: .*\(damaged\|cannot\)" "$work/err" || fail "seed $seed: message: $(cat "$work/err")"
  [ -z "$(ls "$work/frames" 2>/dev/null)" ] || fail "seed $seed: frames were drawn from a damaged file"
  echo "seed $seed: $(head -c 200 "$work/err")"
done
echo "cli damaged results: ok"
