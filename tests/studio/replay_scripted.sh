# The studio's replay through its helper process, in the scripted mode (issue 13):
#  (a) a good results.h5 replays with the curve points and snapshots the file holds (h5py);
#  (b) a file with bytes changed in a dataset in the middle of the file, and a truncated one,
#      are refused with a message in the window; the studio exits normally and its report
#      says the replay failed, naming the dataset;
#  (c) a helper killed with SIGKILL while scrubbing (TRIAX_REPLAY_HELPER_KILL_AFTER): the
#      studio survives, says so, and its kept run and live run go on.
# $1 triax-studio, $2 triax, $3 source dir, $4 scratch dir.
set -euo pipefail
studio="$1"; triax="$2"; src="$3"; work="$4"
rm -rf "$work"; mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
py=/usr/bin/python3
xrun() { LP_NUM_THREADS=2 xvfb-run -a -s "-screen 0 1280x800x24" "$studio" "$@"; }
json() { "$py" -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }

"$triax" run --config "$src/assets/configs/quick.toml" --set sample.count=300 \
  --set "sample.size_m=[0.616,1.232,0.616]" --set sample.porosity=0.45 \
  --set test.axial_strain_max=0.03 --set test.snapshot_interval=0.01 -j 1 \
  --out "$work/run" -q >/dev/null || fail "triax run exit $?"
good="$work/run/results.h5"

# What the file holds, read in-process by h5py; the dataset whose first chunk lies in the
# middle of the file; a copy with bytes changed there, and a truncated copy.
read -r points snaps mid < <("$py" - "$good" "$work/damaged.h5" "$work/truncated.h5" <<'EOF'
import h5py, shutil, sys, os
good, bad, cut = sys.argv[1:4]
chunks = []
with h5py.File(good, "r") as f:
    points, snaps = len(f["curve"]), len(f["snapshots"])
    def visit(name, obj):
        if isinstance(obj, h5py.Dataset) and obj.chunks and obj.size > 0:
            ci = obj.id.get_chunk_info(0)
            chunks.append((ci.byte_offset, ci.size, "/" + name))
    f.visititems(visit)
size = os.path.getsize(good)
off, n, name = min(chunks, key=lambda c: abs(c[0] - size // 2))
shutil.copy(good, bad)
with open(bad, "r+b") as g:
    g.seek(off + n // 2)
    b = g.read(8)
    g.seek(off + n // 2)
    g.write(bytes(x ^ 0x5A for x in b))
shutil.copy(good, cut)
os.truncate(cut, size * 6 // 10)
print(points, snaps, name)
EOF
)
[ "$snaps" -ge 3 ] || fail "the run wrote $snaps snapshots"
echo "file: $points curve points, $snaps snapshots; damaged dataset $mid"

# (a) A good file.
cat >"$work/a.txt" <<EOF
replay $good
expect-replay open
scrub 1
scrub $((snaps - 1))
scrub 0
expect-replay open
EOF
xrun --script "$work/a.txt" --report "$work/a.json" >"$work/a.out" 2>&1 || fail "(a) exit $?: $(cat "$work/a.out")"
[ "$(json "$work/a.json" "d['replay']['state']")" = open ] || fail "(a) $(cat "$work/a.json")"
[ "$(json "$work/a.json" "d['replay']['curve_points']")" = "$points" ] || fail "(a) curve points: $(cat "$work/a.json")"
[ "$(json "$work/a.json" "d['replay']['snapshots']")" = "$snaps" ] || fail "(a) snapshots: $(cat "$work/a.json")"
echo "(a) ok: $(json "$work/a.json" "d['replay']")"

# (b) Damaged mid-file, and truncated: refused, named, the studio exits 0.
for kind in damaged truncated; do
  cat >"$work/b.txt" <<EOF
replay $work/$kind.h5
expect-replay failed
open-dialog files
wait-frames 3
screenshot $work/$kind.png
EOF
  xrun --script "$work/b.txt" --report "$work/$kind.json" >"$work/$kind.out" 2>&1 \
    || fail "($kind) exit $?: $(cat "$work/$kind.out")"
  [ "$(json "$work/$kind.json" "d['replay']['state']")" = failed ] || fail "($kind) $(cat "$work/$kind.json")"
  err=$(json "$work/$kind.json" "d['replay']['error']")
  grep -q "$kind.h5" <<<"$err" || fail "($kind) the error does not name the file: $err"
  [ -s "$work/$kind.png" ] || fail "($kind) no screenshot"
  echo "($kind) ok: $err"
done
err=$(json "$work/damaged.json" "d['replay']['error']")
grep -qF "$mid" <<<"$err" || fail "(damaged) the error does not name $mid: $err"

# (c) The helper killed on the first scrub after opening (4 requests): the studio survives,
# the replay is closed with the signal named, the kept run stays and the live run goes on.
cat >"$work/c.txt" <<EOF
keep-file $good
expect-kept 1
set sample.count=300
set sample.size_m=[0.616,1.232,0.616]
set sample.porosity=0.45
set test.axial_strain_max=0.2
start
wait-state running 60
replay $good
expect-replay open
scrub 2
expect-replay failed
expect-kept 1
wait-frames 5
wait-state running 5
screenshot $work/killed.png
EOF
TRIAX_REPLAY_HELPER_KILL_AFTER=4 xrun --script "$work/c.txt" --report "$work/c.json" >"$work/c.out" 2>&1 \
  || fail "(c) exit $?: $(cat "$work/c.out")"
err=$(json "$work/c.json" "d['replay']['error']")
grep -q "signal 9" <<<"$err" || fail "(c) $err"
[ "$(json "$work/c.json" "d['kept_runs']")" = 1 ] || fail "(c) kept runs: $(cat "$work/c.json")"
[ "$(json "$work/c.json" "d['state']")" = running ] || fail "(c) live run: $(cat "$work/c.json")"
[ "$(json "$work/c.json" "d['steps'] > 0")" = True ] || fail "(c) no steps: $(cat "$work/c.json")"
echo "(c) ok: $err; live run $(json "$work/c.json" "d['state'], d['steps']")"

# The scripted mode itself: a bad line is refused before any window opens (exit 2, FILE:LINE);
# a disabled button fails the script (exit 1), as a click on it would do nothing.
printf 'repeat 2\n  start\n  wiat-frames 3\nend\n' >"$work/bad.txt"
rc=0; "$studio" --script "$work/bad.txt" >"$work/bad.out" 2>&1 || rc=$?
[ $rc -eq 2 ] || fail "bad script: exit $rc"
grep -q "bad.txt:3: unknown command 'wiat-frames'" "$work/bad.out" || fail "bad script: $(cat "$work/bad.out")"
printf 'repeat 2\n  start\n' >"$work/open.txt"
rc=0; "$studio" --script "$work/open.txt" >"$work/open.out" 2>&1 || rc=$?
[ $rc -eq 2 ] && grep -q "open.txt:1: 'repeat' without 'end'" "$work/open.out" || fail "unclosed repeat: exit $rc $(cat "$work/open.out")"
printf 'pause\n' >"$work/disabled.txt"
rc=0; xrun --script "$work/disabled.txt" --report "$work/disabled.json" >"$work/disabled.out" 2>&1 || rc=$?
[ $rc -eq 1 ] || fail "pause while idle: exit $rc"
grep -q "disabled.txt:1: pause: the button is disabled (state idle)" "$work/disabled.out" || fail "$(cat "$work/disabled.out")"
echo "script errors ok"
echo "studio replay scripted: ok"
