# `triax lesson`: the list, outputs (lesson.json with checks, curve.csv), exit codes (2 bad
# input, 4 a failed check) and a headless movie (DISPLAY unset, h264 yuv420p).
source "$(dirname "$0")/common.sh"
out=$("$triax" lesson --list) || fail "--list exited $?"
for n in one-contact rolling-ball incline sandpile triaxial-rolling; do
  grep -q "^$n\$" <<<"$out" || fail "--list does not describe $n"
done
grep -q "Caption:" <<<"$out" || fail "--list shows no caption"

"$triax" lesson one-contact --out "$work/oc" --quiet --set beta=0.3 --movie "$work/oc.mp4" \
  > "$work/oc.txt" || fail "one-contact exited $?"
/usr/bin/python3 - "$work/oc/lesson.json" <<'PY' || fail "lesson.json"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["name"] == "one-contact" and j["parameters"]["beta"] == 0.3, j["parameters"]
assert j["caption"], "no caption"
assert j["all_pass"] and len(j["checks"]) >= 5
for c in j["checks"]:
    for k in ("name", "measured", "expected", "tolerance", "pass"):
        assert k in c, (k, c)
slope = [c for c in j["checks"] if c["name"].startswith("elastic slope kr (loading)")][0]
# kr = beta Ks r^2, Ks = (ks/2) r with ks = alpha kn
kr = 0.3 * (0.04 * 9.6e8 / 2 * 0.05) * 0.05 ** 2
assert abs(slope["measured"] / kr - 1) < 1e-9, (slope, kr)
PY
head -1 "$work/oc/curve.csv" | grep -q "theta_r_rad,moment_nm" || fail "curve.csv header"
probe=$(ffprobe -v error -select_streams v:0 -show_entries stream=codec_name,pix_fmt -of csv=p=0 "$work/oc.mp4")
[ "$probe" = "h264,yuv420p" ] || fail "movie is '$probe'"

set +e
"$triax" lesson one-contact --out "$work/bad" --set bta=1 2> "$work/bad.txt"; rc=$?
set -e
[ $rc -eq 2 ] || fail "a bad key exited $rc, not 2"
grep -q "did you mean 'beta'" "$work/bad.txt" || fail "no suggestion: $(cat "$work/bad.txt")"
set +e
"$triax" lesson nosuch --out "$work/bad" 2> "$work/bad.txt"; rc=$?
set -e
[ $rc -eq 2 ] || fail "an unknown lesson exited $rc, not 2"
# Too little floor friction: the ball slides, the no-slip closed form fails: exit 4.
set +e
"$triax" lesson rolling-ball --out "$work/slip" --quiet --set wall_mu_deg=1 --set eta=0.3 > /dev/null 2>&1; rc=$?
set -e
[ $rc -eq 4 ] || fail "a failed check exited $rc, not 4"
grep -q '"all_pass": false' "$work/slip/lesson.json" || fail "lesson.json of a failed check"
echo "lessons CLI ok"
