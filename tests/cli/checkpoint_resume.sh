# triax run --checkpoint-every / triax resume: runs killed with SIGKILL at random moments
# (several seeds, 1 and 2 threads crossed) always leave a checkpoint that resumes to the
# uninterrupted run's state hash, curve.csv and /curve, and a results.h5 that opens; a
# truncated, damaged or foreign checkpoint, or another config, is refused with exit 2.
source "$(dirname "$0")/common.sh"
# The tiny sample without its thread count (chosen per run here).
[ "${tiny[-2]}" = "-j" ] || fail "common.sh's tiny no longer ends with -j N"
sample=("${tiny[@]:0:${#tiny[@]}-2}")
"$triax" run "${tiny[@]}" --out "$work/ref" -q >"$work/ref.out" || fail "reference run exit $?"
ref_hash=$(grep '^state hash' "$work/ref.out") || fail "no state hash printed"
h5dump -d /curve "$work/ref/results.h5" | grep -v '^HDF5' >"$work/ref.curve"
same_results() {  # $1 dir, $2 what
  cmp -s "$work/ref/curve.csv" "$1/curve.csv" || fail "$2: curve.csv differs"
  h5dump -d /curve "$1/results.h5" | grep -v '^HDF5' >"$1.curve" || fail "$2: /curve unreadable"
  cmp -s "$work/ref.curve" "$1.curve" || fail "$2: /curve differs"
}

killed=0
for seed in 11 12 13 14 15 16; do
  RANDOM=$seed
  d="$work/kill$seed"
  before=$((seed % 2 + 1)); after=$(((seed / 2) % 2 + 1))
  "$triax" run "${sample[@]}" -j $before --checkpoint-every 0.02s --out "$d" -q >/dev/null 2>&1 &
  pid=$!
  # The first checkpoint, then a random moment: wait for it as long as a loaded machine
  # needs (up to 60 s; 5 s was once too short beside the rest of ctest -j2).
  for _ in $(seq 1 12000); do [ -e "$d/checkpoint.h5" ] && break; kill -0 $pid 2>/dev/null || break; sleep 0.005; done
  sleep "0.$(printf %03d $((RANDOM % 350)))"
  if kill -9 $pid 2>/dev/null; then killed=$((killed + 1)); fi
  wait $pid 2>/dev/null || true
  [ -e "$d/checkpoint.h5" ] || fail "seed $seed: no checkpoint after the kill"
  h5dump -H "$d/results.h5" >/dev/null 2>&1 || fail "seed $seed: results.h5 does not open after the kill"
  "$triax" resume "$d" -j $after -q >"$d.out" 2>"$d.err" || fail "seed $seed: resume exit $? ($(cat "$d.err"))"
  grep -qx "$ref_hash" "$d.out" || fail "seed $seed: $(grep '^state hash' "$d.out") after resume, $ref_hash uninterrupted"
  same_results "$d" "seed $seed (threads $before -> $after)"
  echo "seed $seed: threads $before -> $after, resumed to $ref_hash"
done
[ $killed -ge 4 ] || fail "only $killed of 6 runs were still running when killed"

# A run with checkpoints writes the same results as one without; a second resume of a
# finished run changes nothing.
"$triax" resume "$work/kill11" -q >"$work/again.out" 2>&1 || fail "resume of a finished run exit $?"
grep -qx "$ref_hash" "$work/again.out" || fail "resume of a finished run changed the state"
same_results "$work/kill11" "second resume"

expect_refused() {  # $1 what, $2 text the message must hold, then the command
  local what="$1" text="$2"; shift 2
  local rc=0
  "$@" >"$work/refused.out" 2>"$work/refused.err" || rc=$?
  [ $rc -eq 2 ] || fail "$what: exit $rc, expected 2 ($(cat "$work/refused.err"))"
  grep -q -- "$text" "$work/refused.err" || fail "$what: message lacks '$text': $(cat "$work/refused.err")"
}
c="$work/kill12/checkpoint.h5"
mkdir -p "$work/bad"
# truncated
head -c $(($(stat -c %s "$c") / 2)) "$c" >"$work/bad/checkpoint.h5"
expect_refused "truncated checkpoint" "checkpoint.h5" "$triax" resume "$work/bad" -q
# bytes changed inside a dataset's data: refused, naming it
cp "$c" "$work/bad/checkpoint.h5"
damaged=$(/usr/bin/python3 "$(dirname "$0")/damage_dataset.py" "$work/bad/checkpoint.h5")
expect_refused "damaged checkpoint" "checkpoint.h5: /$damaged: damaged" "$triax" resume "$work/bad" -q
# another run's config: the checkpoint copied beside results of a run at 150 kPa
"$triax" run "${tiny[@]}" --set test.sigma3_kpa=150 --set test.axial_strain_max=0.001 \
  --out "$work/other" -q >/dev/null 2>&1 || true
cp "$c" "$work/other/checkpoint.h5"
expect_refused "checkpoint of another run" "test.sigma3_kpa" "$triax" resume "$work/other" -q
# --set that changes the run
expect_refused "--set on resume" "material.beta" "$triax" resume "$work/kill12" --set material.beta=0 -q
expect_refused "no checkpoint" "no checkpoint" "$triax" resume "$work/ref" -q
expect_refused "bad --checkpoint-every" "checkpoint-every" "$triax" run "${tiny[@]}" --checkpoint-every 5parsecs --out "$work/x" -q

# series --resume: a finished pressure is kept, one that lost its results resumes from its
# checkpoint to the same curve.
"$triax" series "${tiny[@]}" --pressures 100,200 --checkpoint-every 0.5% --out "$work/s" -q \
  >/dev/null || fail "series exit $?"
cp -r "$work/s" "$work/s_ref"
rm "$work/s/sigma3_200kPa/results.h5" "$work/s/sigma3_200kPa/curve.csv"
"$triax" series "${tiny[@]}" --pressures 100,200 --resume --out "$work/s" -q >/dev/null \
  2>"$work/s.err" || fail "series --resume exit $?"
grep -q "0 of the 3 snapshots" "$work/s.err" || fail "series --resume did not resume 200 kPa: $(cat "$work/s.err")"
for p in 100 200; do
  cmp -s "$work/s_ref/sigma3_${p}kPa/curve.csv" "$work/s/sigma3_${p}kPa/curve.csv" \
    || fail "series --resume: ${p} kPa curve differs"
done
echo "cli checkpoint resume: ok ($killed runs killed)"
