# Soak of the studio (issue 13): CYCLES rounds of start / pause / resume / stop / reset /
# preset change / replay open + scrub + close / tab and menu open + close, driven by the
# scripted mode (--script, the same calls as the buttons) under xvfb-run, on a 300-sphere
# sample. Reports the studio's RSS (VmRSS) after the first cycle (the baseline: first-use
# allocations such as fonts, GL buffers and the kept run are not growth) and after the
# last, its descriptors, threads and child processes, and fails if
#   - the studio crashed or the script failed (exit code, final status line),
#   - RSS grew by more than MAX_GROWTH_PCT (default 5) % from the baseline,
#   - descriptors or child processes (replay helpers not reaped) grew.
# Usage: soak.sh triax-studio triax SOURCE_DIR SCRATCH_DIR [CYCLES (200)]
# Not in ctest at 200 cycles (minutes); ctest runs a 20-cycle variant (studio_soak_short).
set -euo pipefail
studio="$1"; triax="$2"; src="$3"; work="$4"; cycles="${5:-200}"
max_growth="${MAX_GROWTH_PCT:-5}"
rm -rf "$work"; mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$triax" run --config "$src/assets/configs/quick.toml" --set sample.count=300 \
  --set "sample.size_m=[0.616,1.232,0.616]" --set sample.porosity=0.45 \
  --set test.axial_strain_max=0.03 --set test.snapshot_interval=0.01 -j 1 \
  --out "$work/run" -q >/dev/null || fail "triax run exit $?"
good="$work/run/results.h5"

cat >"$work/soak.txt" <<EOF
rss cold
keep-file $good
expect-kept 1
repeat $((cycles + 1))
  preset quick
  set sample.count=300
  set sample.size_m=[0.616,1.232,0.616]
  set sample.porosity=0.45
  set test.axial_strain_max=0.03
  start
  wait-state running 60
  wait-frames 2
  pause
  wait-state paused 30
  resume
  wait-state running 30
  stop
  wait-state finished 30
  reset
  wait-state idle 30
  replay $good
  expect-replay open
  scrub 2
  close-replay
  expect-replay none
  open-dialog files
  close-dialog
  open-dialog kept
  close-dialog
  open-dialog lessons
  close-dialog
  preset labenne
  rss cycle
end
expect-kept 1
EOF

t0=$(date +%s.%N)
rc=0
LP_NUM_THREADS=2 xvfb-run -a -s "-screen 0 1280x800x24" "$studio" --width 1024 --height 640 \
  --max-fps 60 --script "$work/soak.txt" --report "$work/soak.json" >"$work/soak.out" 2>&1 || rc=$?
t1=$(date +%s.%N)
[ $rc -eq 0 ] || fail "the studio exited $rc: $(tail -5 "$work/soak.out")"
grep -q '^triax-studio: state=' "$work/soak.out" || fail "no final status line: $(tail -5 "$work/soak.out")"
grep -q '"script": "done"' "$work/soak.json" || fail "script: $(cat "$work/soak.json")"

/usr/bin/python3 - "$work/soak.out" "$cycles" "$max_growth" "$t0" "$t1" <<'EOF'
import re, sys
out, cycles, max_growth, t0, t1 = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
rows = []
for line in open(out):
    m = re.match(r"triax-studio: rss (\S+) rss_kb=(\d+) fds=(\d+) threads=(\d+) children=(\d+) frames=(\d+)", line)
    if m:
        rows.append((m.group(1),) + tuple(int(x) for x in m.groups()[1:]))
cold = [r for r in rows if r[0] == "cold"]
cyc = [r for r in rows if r[0] == "cycle"]
if len(cyc) != cycles + 1:
    sys.exit(f"FAIL: {len(cyc)} cycles reported, expected {cycles + 1}")
base, end = cyc[0], cyc[-1]
growth = 100.0 * (end[1] - base[1]) / base[1]
peak = max(r[1] for r in cyc)
print(f"soak: cycles={cycles} (+1 warm-up) wall_s={t1 - t0:.1f} frames={end[5]}")
print(f"soak: rss_kb cold={cold[0][1]} after_warmup={base[1]} end={end[1]} peak={peak} growth={growth:+.2f} %")
print(f"soak: fds {base[2]} -> {end[2]}, threads {base[3]} -> {end[3]}, children {base[4]} -> {end[4]}")
bad = []
if growth > max_growth: bad.append(f"RSS grew {growth:.2f} % (> {max_growth} %)")
if end[2] > base[2]: bad.append(f"descriptors grew {base[2]} -> {end[2]}")
if end[4] > base[4]: bad.append(f"child processes grew {base[4]} -> {end[4]} (helpers not reaped)")
if bad: sys.exit("FAIL: " + "; ".join(bad))
print("studio soak: ok")
EOF
