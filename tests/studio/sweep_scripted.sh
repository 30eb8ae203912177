# The studio's Sweep panel in scripted mode under Xvfb: a beta sweep of three tiny rows runs
# through the farm in the background while the GUI draws; every row ends with its curve as
# an overlay, sweep.csv is written, and the peak rises with beta (paper §6: rolling
# resistance raises the strength).
set -euo pipefail
studio="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"; cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
LP_NUM_THREADS=1 timeout 300 xvfb-run -a -s '-screen 0 1600x1000x24' "$studio" \
  --config "$src/assets/configs/quick.toml" --set sample.count=300 \
  --set "sample.size_m=[0.616,1.232,0.616]" --set sample.porosity=0.45 \
  --set test.axial_strain_max=0.03 --set test.threads=1 \
  --sweep material.beta=0,0.06,0.12 --sweep-jobs 2 --width 1600 --height 1000 \
  --screenshot "$work/sweep.png" --quit-when-done >"$work/out" 2>&1 || fail "studio exit $?: $(cat "$work/out")"
line=$(grep "triax-studio: sweep " "$work/out") || fail "no sweep line: $(cat "$work/out")"
echo "$line"
for want in rows=3 done=3 failed=0 overlays=3 finished=1; do
  [[ "$line" == *" $want"* ]] || fail "want $want in: $line"
done
dir=$(sed -n 's/.* dir=//p' <<<"$line")
[ -s "$dir/sweep.csv" ] || fail "no $dir/sweep.csv"
[ "$(stat -c %s "$work/sweep.png")" -gt 50000 ] || fail "screenshot missing or blank"
/usr/bin/python3 - "$dir/sweep.csv" <<'PY' || fail "sweep.csv"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [r["status"] for r in rows] == ["done"] * 3, rows
q = [float(r["peak_deviator_kpa"]) for r in rows]
assert q[0] < q[1] < q[2], q
PY
echo "studio sweep panel: ok"
