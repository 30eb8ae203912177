# triax resume across engine versions: a checkpoint of another physics version is refused
# with both versions named and continues with --allow-other-engine, which says on stderr
# and in summary.json and results.h5's /summary that the run is no longer bitwise; one of
# another state layout (version or fingerprint) is refused even then; one written before
# physics versions counts as another engine. $4: the checkpoint_header tool.
source "$(dirname "$0")/common.sh"
header="$4"
"$triax" run "${tiny[@]}" --checkpoint-every 1% --out "$work/ref" -q >"$work/ref.out" \
  || fail "reference run exit $?"
ref_hash=$(grep '^state hash' "$work/ref.out") || fail "no state hash printed"
[ -e "$work/ref/checkpoint_prev.h5" ] || fail "no checkpoint_prev.h5 to resume from"
physics=$("$header" "$work/ref/checkpoint.h5" /physics_version) || fail "no /physics_version"
layout=$("$header" "$work/ref/checkpoint.h5" /state_layout) || fail "no /state_layout"
"$header" "$work/ref/checkpoint.h5" /layout_fingerprint >/dev/null || fail "no /layout_fingerprint"
grep -q '"notes"' "$work/ref/summary.json" && fail "a plain run has notes: $(cat "$work/ref/summary.json")"

# A copy of the run whose checkpoint_prev.h5 gets `$2 $3` in its header.
edited() {  # $1 dir, $2 /name, $3 value or --delete
  rm -rf "$1"; cp -r "$work/ref" "$1"
  "$header" "$1/checkpoint_prev.h5" "$2" "$3" >/dev/null || fail "cannot edit $2 in $1"
}
expect_refused() {  # $1 what, then texts the message must hold, then -- and the command
  local what="$1" rc=0; shift
  local texts=()
  while [ "$1" != "--" ]; do texts+=("$1"); shift; done
  shift
  "$@" >"$work/refused.out" 2>"$work/refused.err" || rc=$?
  [ $rc -eq 2 ] || fail "$what: exit $rc, expected 2 ($(cat "$work/refused.err"))"
  for t in "${texts[@]}"; do
    grep -q -- "$t" "$work/refused.err" || fail "$what: message lacks '$t': $(cat "$work/refused.err")"
  done
}
continued_not_bitwise() {  # $1 dir, $2 what the notes must hold
  "$triax" resume "$1" --previous --allow-other-engine -q >"$1.out" 2>"$1.err" \
    || fail "$1: --allow-other-engine: exit $? ($(cat "$1.err"))"
  grep -q "not bitwise" "$1.err" || fail "$1: nothing said on stderr: $(cat "$1.err")"
  grep -q "\"notes\": \".*$2.*not bitwise" "$1/summary.json" \
    || fail "$1: summary.json does not record it: $(cat "$1/summary.json")"
  h5dump -a /summary/notes "$1/results.h5" | grep -q "not bitwise" \
    || fail "$1: results.h5's /summary does not record it"
  grep -q '"status": "completed"' "$1/summary.json" || fail "$1: did not complete"
  # (the physics is in truth the same here, so the bits are too)
  grep -qx "$ref_hash" "$1.out" || fail "$1: $(grep '^state hash' "$1.out"), $ref_hash uninterrupted"
}

other=$((physics + 1))
edited "$work/physics" /physics_version $other
expect_refused "another physics version" "physics version $other" "physics version $physics" \
  "--allow-other-engine" -- "$triax" resume "$work/physics" --previous -q
continued_not_bitwise "$work/physics" "physics version $other"
echo "physics version $other checkpoint: refused, then continued with --allow-other-engine"

# Written before physics versions: neither the physics version nor the fingerprint.
edited "$work/old" /physics_version --delete
"$header" "$work/old/checkpoint_prev.h5" /layout_fingerprint --delete >/dev/null || fail "cannot delete"
expect_refused "a checkpoint from before physics versions" "before physics versions" \
  "physics version $physics" -- "$triax" resume "$work/old" --previous -q
continued_not_bitwise "$work/old" "before physics versions"

edited "$work/layout" /state_layout $((layout - 1))
expect_refused "another state layout" "state layout $((layout - 1))" "layout $layout" -- \
  "$triax" resume "$work/layout" --previous --allow-other-engine -q
edited "$work/print" /layout_fingerprint 12345
expect_refused "another layout fingerprint" "fingerprint 0000000000003039" -- \
  "$triax" resume "$work/print" --previous --allow-other-engine -q
echo "cli checkpoint versions: ok"
