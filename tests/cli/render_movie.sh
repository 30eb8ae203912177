# triax render with DISPLAY unset: PNG frames and an H.264 yuv420p movie of the snapshots.
source "$(dirname "$0")/common.sh"
unset DISPLAY
"$triax" run "${tiny[@]}" --out "$work/out" -q >/dev/null || fail "run"
"$triax" render "$work/out/results.h5" --out "$work/frames" --view both --width 320 \
  --height 240 --movie "$work/movie.mp4" 2>"$work/err" || fail "render: $(cat "$work/err")"
n=$(ls "$work/frames"/frame_*.png | wc -l)
[ "$n" -ge 3 ] || fail "only $n frames"
probe=$(ffprobe -v error -select_streams v:0 -count_frames \
  -show_entries stream=codec_name,pix_fmt,nb_read_frames -of csv=p=0 "$work/movie.mp4")
echo "ffprobe: $probe"
[ "$probe" = "h264,yuv420p,$n" ] || fail "movie is '$probe', want h264,yuv420p,$n"
set +e; "$triax" render "$work/missing.h5" --out "$work/x" 2>"$work/err2"; code=$?; set -e
[ "$code" -eq 2 ] || fail "missing file: exit $code"
echo "cli render: ok"
