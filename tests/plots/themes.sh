# The themes on a tiny run, with DISPLAY unset: `triax plot --theme light` is light (PNG
# pixels, SVG page), dark is the page colour it always had; `triax render --theme light`
# frames are light (plain and --with-plots), dark keeps the old clear colour; a bad
# --theme exits 2 naming it; `triax run --movie` writes the composed view (3-D beside
# q-eps1 and epsv-eps1) with non-blank plot regions in its frames.
source "$(dirname "$0")/../cli/common.sh"
unset DISPLAY
stats="/usr/bin/python3 $(dirname "$0")/pixel_stats.py"
# The run's movie from 11 snapshots (a curve point and a snapshot every 0.3 %).
"$triax" run "${tiny[@]}" --set test.record_interval=0.003 --out "$work/run" \
  --movie "$work/run.mp4" -q >/dev/null 2>"$work/err" || fail "run --movie: $(cat "$work/err")"

# triax plot: light page and panels, dark as before (the studio's window colour 23,26,31).
"$triax" plot "$work/run" --theme light --size 800x500 --out "$work/light.png" 2>/dev/null ||
  fail "plot --theme light"
$stats "$work/light.png" --expect luminance '>' 215 --expect corner = 250,250,250 || fail "light png"
"$triax" plot "$work/run" --size 800x500 --out "$work/dark.png" 2>/dev/null || fail "plot (dark)"
$stats "$work/dark.png" --expect luminance '<' 50 --expect corner = 23,26,31 || fail "dark png"
"$triax" plot "$work/run" --theme light --out "$work/light.svg" 2>/dev/null || fail "plot svg"
grep -q '<rect x="0" y="0" [^>]*fill="#fafafa"' "$work/light.svg" ||
  fail "light svg page: $(grep -m1 '<rect' "$work/light.svg")"

# triax render: the 3-D view's clear colour and the composed frame.
for t in light dark; do
  "$triax" render "$work/run/results.h5" --theme $t --view both --width 320 --height 240 \
    --every 100 --out "$work/render_$t" 2>/dev/null || fail "render --theme $t"
done
$stats "$work/render_light/frame_00000.png" --expect corner '~' 247,247,249 \
  --expect luminance '>' 200 || fail "light render"
# Dark: the clear colour (0.10, 0.11, 0.13) it had before themes.
$stats "$work/render_dark/frame_00000.png" --expect corner '~' 26,28,33 \
  --expect luminance '<' 80 || fail "dark render"
"$triax" render "$work/run/results.h5" --theme light --with-plots --width 640 --height 360 \
  --every 100 --out "$work/wp_light" 2>/dev/null || fail "render --with-plots --theme light"
$stats "$work/wp_light/frame_00000.png" --expect luminance ">" 170 || fail "light with-plots"

# A bad theme: exit 2 with the value named, for each command.
for cmd in "plot $work/run --out $work/x.png" "render $work/run/results.h5 --out $work/x" \
  "run ${tiny[*]} --out $work/x --movie $work/x.mp4"; do
  set +e; "$triax" $cmd --theme sepia >/dev/null 2>"$work/e"; code=$?; set -e
  [ $code = 2 ] && grep -q "'sepia'" "$work/e" || fail "$cmd --theme sepia: exit $code, $(cat "$work/e")"
done

# triax run --movie: h264 1280x720 of the composed view, one frame per snapshot; the
# plot regions (right: q above, epsv below) and the 3-D view are not blank.
probe=$(ffprobe -v error -select_streams v:0 -count_frames \
  -show_entries stream=codec_name,pix_fmt,width,height,nb_read_frames -of csv=p=0 "$work/run.mp4")
nsnap=$(h5ls "$work/run/results.h5/snapshots" | wc -l)
echo "ffprobe run.mp4: $probe ($nsnap snapshots)"
[ "$probe" = "h264,1280,720,yuv420p,$nsnap" ] || fail "run movie is '$probe'"
last=$((nsnap - 1))
$stats "$work/run.mp4" --frame $last --crop 704,0,576,360 --expect ink '>' 0.015 \
  --expect colours '>' 500 || fail "q-eps1 panel blank"
$stats "$work/run.mp4" --frame $last --crop 704,360,576,360 --expect ink '>' 0.015 \
  --expect colours '>' 500 || fail "epsv-eps1 panel blank"
$stats "$work/run.mp4" --frame $last --crop 0,0,704,720 --expect ink '>' 0.05 ||
  fail "3-D view blank"
echo "plots themes: ok"
