# triax plot on a tiny run and a 3-pressure tiny series (PNG size and not blank; SVG parses
# as XML with one curve per test), results.xdmf in ParaView (pvpython), the Python examples,
# and --with-plots / --side-by-side movies (h264, yuv420p) with DISPLAY unset.
source "$(dirname "$0")/../cli/common.sh"
unset DISPLAY
py=/usr/bin/python3
here="$(dirname "$0")"
"$triax" run "${tiny[@]}" --set test.snapshot_interval=0.005 --out "$work/run" -q >/dev/null || fail "run"
"$triax" run "${tiny[@]}" --set test.snapshot_interval=0.005 --set material.beta=0 \
  --out "$work/beta0" -q >/dev/null || fail "run beta=0"
"$triax" series "${tiny[@]}" --pressures 100,200,300 --out "$work/series" -q >/dev/null || fail "series"

# Figures: PNG at the requested size, not blank.
for what in curves mohr macro fabric; do
  for d in run series; do
    "$triax" plot "$work/$d" --what $what --size 1200x800 --out "$work/fig/${d}_$what.png" \
      2>>"$work/err" || fail "plot $d $what: $(cat "$work/err")"
    $py "$here/check_png.py" "$work/fig/${d}_$what.png" 1200 800 || fail "png $d $what"
    "$triax" plot "$work/$d" --what $what --out "$work/fig/${d}_$what.svg" 2>>"$work/err" ||
      fail "plot svg $d $what"
  done
done
# SVG: XML with one q-eps1 curve per test (and one Mohr circle per test).
$py - "$work/fig" <<'PY' || fail "svg"
import sys, xml.etree.ElementTree as ET
ns = "{http://www.w3.org/2000/svg}"
def curves(path, plot_prefix):
    root = ET.parse(path).getroot()
    for g in root.iter(ns + "g"):
        if g.get("class") == "plot" and g.get("data-label", "").startswith(plot_prefix):
            return [s for s in g.iter(ns + "g") if s.get("class") == "line"
                    and s.get("data-label", "").startswith(("σ3 =", "sigma3 ="))
                    and s.find(ns + "polyline") is not None]
    sys.exit("no plot %r in %s" % (plot_prefix, path))
for src, n in (("run", 1), ("series", 3)):
    for fig, prefix in (("curves", "deviator"), ("mohr", "Mohr")):
        got = len(curves("%s/%s_%s.svg" % (sys.argv[1], src, fig), prefix))
        print("%s %s: %d curves" % (src, fig, got))
        if got != n:
            sys.exit("FAIL: %s %s has %d curves, want %d" % (src, fig, got, n))
PY
# Bad input: exit 2 with the value named.
set +e; "$triax" plot "$work/run" --out "$work/x.jpg" 2>"$work/e2"; c1=$?
"$triax" plot "$work/run" --what sweep --out "$work/x.png" 2>>"$work/e2"; c2=$?
"$triax" plot "$work/run" --size 10x10 --out "$work/x.png" 2>>"$work/e2"; c3=$?; set -e
[ "$c1$c2$c3" = "222" ] || fail "bad input exits $c1 $c2 $c3: $(cat "$work/e2")"

# A sweep table in the documented shape (keys, status, E, nu, phi, psi, q_peak).
mkdir -p "$work/sweep"
printf 'row,material.beta,test.sigma3_kpa,status,E_mpa,nu,phi_deg,psi_deg,q_peak_kpa\n0,0,100,done,50,0.3,28,5,180\n1,0.06,100,done,55,0.29,31,7,220\n2,0.12,100,done,60,0.28,34,9,270\n' \
  >"$work/sweep/sweep.csv"
"$triax" plot "$work/sweep" --out "$work/fig/sweep.png" --size 1200x800 2>>"$work/err" || fail "plot sweep"
$py "$here/check_png.py" "$work/fig/sweep.png" 1200 800 || fail "png sweep"

# ParaView opens results.xdmf: snapshot count, points and named arrays.
nsnap=$(h5ls "$work/run/results.h5/snapshots" | wc -l)
if command -v pvpython >/dev/null; then
  pvpython "$here/check_xdmf.py" "$work/run/results.xdmf" "$nsnap" 300 2>&1 | grep -v "^$" | tail -5 |
    tee "$work/pv" ; grep -q "xdmf: ok" "$work/pv" || fail "pvpython on results.xdmf"
else
  echo "SKIP: pvpython not installed (Debian python3-paraview): results.xdmf not opened"
fi

# examples/paraview_spheres.py renders a snapshot (pvbatch draws through X: xvfb-run).
if command -v pvbatch >/dev/null && command -v xvfb-run >/dev/null; then
  pvshot() {
    xvfb-run -a -s '-screen 0 1280x800x24' pvbatch "$src/examples/paraview_spheres.py" \
      "$work/run/results.xdmf" "$work/fig/paraview.png" >"$work/pvb" 2>&1
  }
  # Up to three tries: on a loaded machine pvbatch sometimes loses its fresh Xvfb display
  # ("bad X server connection"), which is the X set-up, not the script.
  ok=0
  for try in 1 2 3; do
    if pvshot; then ok=1; break; fi
    sleep 2
  done
  if [ $ok = 1 ]; then
    grep "paraview_spheres:" "$work/pvb"
    $py "$here/check_png.py" "$work/fig/paraview.png" 1280 720 || fail "paraview picture"
  elif grep -q "bad X server connection" "$work/pvb"; then
    echo "WARNING: pvbatch could not connect to Xvfb in 3 tries: examples/paraview_spheres.py not checked"
  else
    fail "paraview_spheres.py: $(grep -v '^ *[0-9]* *0x' "$work/pvb" | tail -5)"
  fi
else
  echo "SKIP: pvbatch or xvfb-run not installed: examples/paraview_spheres.py not run"
fi

# The Python examples on the quick result.
(cd "$src/examples" && $py plot_run.py "$work/run" "$work/fig/py_run.png" &&
  $py plot_series.py "$work/series" "$work/fig/py_series.png" &&
  $py plot_sweep.py "$work/sweep" "$work/fig/py_sweep.png") || fail "python examples"

# Movies: --with-plots and --side-by-side, h264 yuv420p, one frame per snapshot.
"$triax" render "$work/run/results.h5" --with-plots --view both --width 640 --height 360 \
  --out "$work/wp" --movie "$work/with_plots.mp4" 2>"$work/err" || fail "with-plots: $(cat "$work/err")"
"$triax" render "$work/beta0/results.h5" "$work/run/results.h5" --side-by-side --cut --width 640 \
  --height 360 --out "$work/sbs" --movie "$work/side.mp4" 2>"$work/err" || fail "side-by-side: $(cat "$work/err")"
for m in with_plots side; do
  probe=$(ffprobe -v error -select_streams v:0 -count_frames \
    -show_entries stream=codec_name,pix_fmt,width,height,nb_read_frames -of csv=p=0 "$work/$m.mp4")
  echo "ffprobe $m: $probe"
  [ "$probe" = "h264,640,360,yuv420p,$nsnap" ] || fail "$m movie is '$probe', want h264,640,360,yuv420p,$nsnap"
done
$py "$here/check_png.py" "$work/wp/frame_00000.png" 640 360 || fail "with-plots frame"
echo "plots: ok"
