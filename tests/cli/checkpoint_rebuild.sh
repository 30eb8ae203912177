# A checkpoint survives a rebuild that does not change the physics: a checkpoint written
# by this triax resumes, accepted as the same engine and to the uninterrupted run's state
# hash, in a triax built from a copy of the tree with a comment added to engine/world.cpp
# and a lesson's title changed. Too slow for the suite (a second configure and build);
# run by hand: bash tests/cli/checkpoint_rebuild.sh build/bin/triax . /tmp/rebuild
# (ccache, when CMAKE_CXX_COMPILER_LAUNCHER can find it, makes the second build cheap).
source "$(dirname "$0")/common.sh"
src=$(cd "$src" && pwd)
"$triax" run "${tiny[@]}" --checkpoint-every 1% --out "$work/ref" -q >"$work/ref.out" \
  || fail "reference run exit $?"
ref_hash=$(grep '^state hash' "$work/ref.out") || fail "no state hash printed"
[ -e "$work/ref/checkpoint_prev.h5" ] || fail "no checkpoint_prev.h5 to resume from"
engine_of() { h5dump -d /engine_version -d /physics_version -d /state_layout -d /layout_fingerprint "$1" | grep -v '^HDF5'; }
engine_of "$work/ref/checkpoint.h5" >"$work/ref.engine" || fail "no /engine_version"

# The copy, edited: text only.
mkdir -p "$work/tree"
(cd "$src" && git ls-files -z --cached --others --exclude-standard | xargs -0 cp --parents -t "$work/tree")
printf '\n// A comment that changes no physics.\n' >>"$work/tree/engine/world.cpp"
sed -i 's/Rolling ball: rolling resistance stops a ball rolling on a floor/Rolling ball: how rolling resistance stops a ball/' \
  "$work/tree/engine/lessons/lesson_rolling_ball.cpp"
cmp -s "$src/engine/world.cpp" "$work/tree/engine/world.cpp" && fail "world.cpp not edited"
cmp -s "$src/engine/lessons/lesson_rolling_ball.cpp" "$work/tree/engine/lessons/lesson_rolling_ball.cpp" \
  && fail "the lesson not edited"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
start=$(date +%s)
cmake -S "$work/tree" -B "$work/tree/build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
  >"$work/configure.log" 2>&1 || fail "configure failed: $(tail -5 "$work/configure.log")"
nice cmake --build "$work/tree/build" -j2 --target triax >"$work/build.log" 2>&1 \
  || fail "build failed: $(tail -20 "$work/build.log")"
echo "second triax built in $(( $(date +%s) - start )) s"
triax2="$work/tree/build/bin/triax"
# (the presets in assets/lessons override the built-in title when listed: look in the binary)
grep -q "how rolling resistance stops a ball" "$triax2" || fail "the rebuilt triax lacks the new title"

cp -r "$work/ref" "$work/resumed"
rm "$work/resumed/checkpoint.h5"  # the rebuilt triax writes it anew from checkpoint_prev.h5
"$triax2" resume "$work/resumed" --previous --checkpoint-every 1% -q >"$work/resumed.out" 2>"$work/resumed.err" \
  || fail "the rebuilt triax refused the checkpoint: exit $? ($(cat "$work/resumed.err"))"
grep -q "not bitwise" "$work/resumed.err" && fail "resumed as another engine: $(cat "$work/resumed.err")"
grep -q '"notes"' "$work/resumed/summary.json" && fail "notes recorded: $(cat "$work/resumed/summary.json")"
grep -qx "$ref_hash" "$work/resumed.out" \
  || fail "$(grep '^state hash' "$work/resumed.out") after the rebuild, $ref_hash uninterrupted"
cmp -s "$work/ref/curve.csv" "$work/resumed/curve.csv" || fail "curve.csv differs"
engine_of "$work/resumed/checkpoint.h5" >"$work/resumed.engine" || fail "no new checkpoint"
cmp -s "$work/ref.engine" "$work/resumed.engine" || fail "the rebuilt engine has another version"
echo "cli checkpoint rebuild: ok (resumed to $ref_hash)"
