# The studio's Save state / Continue from checkpoint in scripted mode under Xvfb, against
# `triax run` of the same config (tiny sample, 1 thread):
#   1. a studio run saves its state at eps1 = 1 % of a 3 % shear into D and runs on to the
#      end: its state hash is the uninterrupted `triax run`'s;
#   2. `triax resume D` finishes the saved run: same state hash, same curve.csv (bitwise);
#   3. the studio continued from (a copy of) D ends with the same hash and the whole curve;
#   4. a damaged, a truncated and a foreign (format version) checkpoint are refused in the
#      window with the reader's message, and the studio keeps running;
#   5. a checkpoint whose reading crashes (a test hook aborts the probe helper) is refused,
#      and the studio keeps running.
set -euo pipefail
studio="$1"; triax="$2"; src="$3"; work="$4"
rm -rf "$work"; mkdir -p "$work"; cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
cfg=(--config "$src/assets/configs/quick.toml" --set sample.count=300
     --set "sample.size_m=[0.616,1.232,0.616]" --set sample.porosity=0.45
     --set test.axial_strain_max=0.03 --set test.snapshot_interval=0.01 --set test.threads=1)
studio_run() {  # $1 name, then the studio's arguments
  local name="$1"; shift
  LP_NUM_THREADS=1 timeout 120 xvfb-run -a -s '-screen 0 1600x1000x24' "$studio" "${cfg[@]}" \
    --width 1600 --height 1000 --report "$work/$name.json" --screenshot "$work/$name.png" "$@" \
    >"$work/$name.out" 2>&1 || fail "studio ($name) exit $?: $(cat "$work/$name.out")"
}
field() {  # $1 report, $2 key
  /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])' "$1" "$2"
}

"$triax" run "${cfg[@]}" --out "$work/ref" -q >"$work/ref.out" \
  || fail "triax run exit $?"
ref_hash=$(sed -n 's/^state hash //p' "$work/ref.out")
[ -n "$ref_hash" ] || fail "no state hash from triax run"
ref_rows=$(($(wc -l <"$work/ref/curve.csv") - 1))

# 1. Save state mid-shear; the studio's own run goes on to the end.
studio_run saved --autorun --save-state-at-strain 0.01 --save-dir "$work/D" --quit-when-done
[ "$(field saved.json state)" = finished ] || fail "studio run: $(cat saved.json)"
[ "$(field saved.json state_hash)" = "$ref_hash" ] \
  || fail "studio run ends with hash $(field saved.json state_hash), triax run $ref_hash"
[ "$(field saved.json saved_state_dir)" = "$work/D" ] || fail "no state saved: $(cat saved.json)"
for f in checkpoint.h5 results.h5 curve.csv summary.json; do
  [ -s "D/$f" ] || fail "Save state wrote no D/$f"
done
saved_rows=$(($(wc -l <D/curve.csv) - 1))
# Saved in the shear, past 1 % (record every 0.1 %: 10 shear rows), before its end.
[ "$saved_rows" -ge 11 ] && [ "$saved_rows" -lt "$ref_rows" ] \
  || fail "saved curve has $saved_rows rows (want 11 to $((ref_rows - 1)))"
h5dump -H D/results.h5 >/dev/null || fail "D/results.h5 does not open"
cp -r D D2

# 2. triax resume finishes it bitwise.
"$triax" resume D -j 1 -q >resume.out 2>resume.err || fail "triax resume D exit $?: $(cat resume.err)"
grep -qx "state hash $ref_hash" resume.out || fail "resume: $(grep 'state hash' resume.out), want $ref_hash"
cmp -s D/curve.csv ref/curve.csv || fail "resumed curve.csv differs from triax run's"

# 3. The studio continues it: the whole curve, the same end state.
studio_run continued --continue-from "$work/D2" --quit-when-done
[ "$(field continued.json continued)" = True ] || fail "not continued: $(cat continued.json)"
[ "$(field continued.json state)" = finished ] || fail "continued run: $(cat continued.json)"
[ "$(field continued.json state_hash)" = "$ref_hash" ] \
  || fail "continued studio run ends with hash $(field continued.json state_hash), want $ref_hash"
[ "$(field continued.json curve_points)" = "$ref_rows" ] \
  || fail "continued run shows $(field continued.json curve_points) curve points, want $ref_rows"
grep -q "continuing $work/D2/checkpoint.h5 from step" continued.json || fail "no message: $(cat continued.json)"
[ "$(stat -c %s continued.png)" -gt 50000 ] || fail "continued screenshot missing or blank"

# 4. Damaged, truncated, foreign checkpoints: refused in the window, the studio keeps running.
c=D2/checkpoint.h5
mkdir -p bad trunc
cp "$c" bad/checkpoint.h5
/usr/bin/python3 "$src/tests/cli/damage_dataset.py" bad/checkpoint.h5 >/dev/null
head -c $(($(stat -c %s "$c") / 2)) "$c" >trunc/checkpoint.h5
mkdir -p foreign  # of another format version
cp "$c" foreign/checkpoint.h5
/usr/bin/python3 -c 'import h5py,sys; f = h5py.File(sys.argv[1], "r+"); f["format_version"][0] = 99' \
  foreign/checkpoint.h5
for d in bad trunc foreign; do
  studio_run "refused_$d" --continue-from "$work/$d" --after-seconds 2 --quit
  msg=$(field "refused_$d.json" message)
  [[ "$msg" == "cannot continue from the checkpoint: "*"$work/$d/checkpoint.h5"* ]] \
    || fail "$d checkpoint: message '$msg'"
  [ "$(field "refused_$d.json" state)" = idle ] || fail "$d checkpoint was run: $(cat "refused_$d.json")"
  echo "$d: $msg"
done
# 5. A checkpoint that crashes the reader (the probe helper aborts, as libhdf5 would on a
# crafted file): the studio says so and keeps running; nothing is loaded.
TRIAX_PROBE_HELPER_CRASH=1 studio_run refused_crash --continue-from "$work/D2" --after-seconds 2 --quit
msg=$(field refused_crash.json message)
[[ "$msg" == "cannot continue from the checkpoint: the checkpoint reader crashed on it (signal 6"* ]] \
  || fail "crashing reader: message '$msg'"
[ "$(field refused_crash.json state)" = idle ] || fail "crashed probe, run started: $(cat refused_crash.json)"
echo "crash: $msg"
echo "studio save state / continue: ok (hash $ref_hash, $saved_rows of $ref_rows rows saved)"
