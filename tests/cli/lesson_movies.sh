# Lesson movies and the lesson set (`triax lesson --all --movies DIR`), headless: each movie is
# h264/yuv420p of the stated size and length, its plot and caption regions are drawn on (pixel
# statistics of an extracted frame), --theme light is light, --size is validated, and
# DIR/index.html links five movies that exist and lists every check of every lesson.json.
# Shortened lessons (--set) and few frames: the same code as the full movies, in seconds.
source "$(dirname "$0")/common.sh"
unset DISPLAY
frames=8 hold=0.2 fps=30
length=$((frames + 6))  # frames over the lesson + the held end (0.2 s at 30 fps)
short=(--set sandpile.count=200 --set sandpile.fill_s=0.5 --set sandpile.max_time_s=1.5
       --set triaxial-rolling.count=200 --set triaxial-rolling.porosity=0.45
       --set triaxial-rolling.axial_strain_max=0.01 --set triaxial-rolling.threads=1
       --set incline.duration_s=0.2 --set incline.sweep_rate_deg_per_s=20
       --set one-contact.cycles=1)
"$triax" lesson --all --movies "$work/set" --frames $frames --hold $hold --size 640x360 \
  --quiet "${short[@]}" > "$work/set.txt" 2>&1 || fail "--all exited $?: $(tail -5 "$work/set.txt")"
grep -q "FAIL" "$work/set.txt" && fail "a check failed: $(grep FAIL "$work/set.txt")"

probe() {  # codec,width,height,pix_fmt,frames
  ffprobe -v error -select_streams v:0 -count_frames \
    -show_entries stream=codec_name,width,height,pix_fmt,nb_read_frames -of csv=p=0 "$1"
}
# The frame's pixels as raw RGB, for the statistics below.
frame_rgb() {  # movie frame_index out.rgb
  ffmpeg -v error -y -i "$1" -vf "select=eq(n\,$2)" -vframes 1 -f rawvideo -pix_fmt rgb24 "$3"
}
# Regions (fractions of the frame) must hold drawing: more than 1 % of their pixels differ
# from the region's commonest colour by more than 40 in a channel.
regions_drawn() {  # file.rgb width height
  /usr/bin/python3 - "$@" <<'PY'
import sys, collections
data, w, h = open(sys.argv[1], "rb").read(), int(sys.argv[2]), int(sys.argv[3])
assert len(data) == w * h * 3, (len(data), w, h)
step = max(1, w // 640)  # every pixel of a 640-wide frame, a sample of larger ones
def drawn(name, x0, y0, x1, y1):
    px = [tuple(data[3 * (y * w + x):3 * (y * w + x) + 3])
          for y in range(int(y0 * h), int(y1 * h), step)
          for x in range(int(x0 * w), int(x1 * w), step)]
    bg = collections.Counter(px).most_common(1)[0][0]
    ink = sum(1 for p in px if max(abs(a - b) for a, b in zip(p, bg)) > 40) / len(px)
    print(f"{name}: {100 * ink:.1f} % drawn")
    assert ink > 0.01, f"the {name} region is blank"
drawn("plot", 0.58, 0.10, 0.98, 0.45)
drawn("caption", 0.0, 0.86, 0.75, 0.99)
drawn("3-D view", 0.02, 0.10, 0.53, 0.80)
PY
}
for n in one-contact rolling-ball incline sandpile triaxial-rolling; do
  m="$work/set/$n.mp4"
  [ -s "$m" ] || fail "no movie $m"
  p=$(probe "$m")
  [ "$p" = "h264,640,360,yuv420p,$length" ] || fail "$n: movie is '$p', want h264,640,360,yuv420p,$length"
  [ -s "$work/set/$n.png" ] || fail "$n: no still frame"
  frame_rgb "$m" $((frames / 2)) "$work/$n.rgb"
  regions_drawn "$work/$n.rgb" 640 360 > "$work/$n.regions" || fail "$n: $(cat "$work/$n.regions")"
done
echo "five movies: h264,640x360,yuv420p,$length frames; plot, caption and view drawn"

# index.html: five <video> with relative links to movies that exist, every check listed.
/usr/bin/python3 - "$work/set" <<'PY' || fail "index.html"
import html, json, os, re, sys
d = sys.argv[1]
page = open(os.path.join(d, "index.html"), encoding="utf-8").read()
videos = re.findall(r'<video[^>]*\ssrc="([^"]+)"', page)
assert len(videos) == 5, videos
for v in videos:
    assert not v.startswith(("/", "http")), f"{v} is not a relative link"
    assert os.path.getsize(os.path.join(d, v)) > 0, v
for still in re.findall(r'<img[^>]*\ssrc="([^"]+)"', page):
    assert os.path.getsize(os.path.join(d, still)) > 0, still
assert page.count('<ol class="captions">') == 5, "a lesson without its captions"
text = html.unescape(page)
n = 0
for name in ("one-contact", "rolling-ball", "incline", "sandpile", "triaxial-rolling"):
    j = json.load(open(os.path.join(d, name, "lesson.json")))
    assert j["all_pass"], name
    assert j["checks"], name
    for c in j["checks"]:
        assert c["name"] in text, (name, c["name"])
        n += 1
assert text.count(">ok<") == n, (text.count(">ok<"), n)
print(f"index.html: 5 movies, {n} checks, all passed")
PY

# The stated sizes: 1280x720 by default, --size 1920x1080; the light theme is light.
"$triax" lesson one-contact --out "$work/oc" --movie "$work/oc.mp4" --frames 4 --hold 0 \
  --set cycles=1 --quiet > /dev/null || fail "default size exited $?"
p=$(probe "$work/oc.mp4")
[ "$p" = "h264,1280,720,yuv420p,4" ] || fail "default movie is '$p'"
"$triax" lesson rolling-ball --out "$work/rb" --movie "$work/rb.mp4" --frames 3 --hold 0 \
  --size 1920x1080 --theme light --quiet > /dev/null || fail "--size 1920x1080 exited $?"
p=$(probe "$work/rb.mp4")
[ "$p" = "h264,1920,1080,yuv420p,3" ] || fail "--size 1920x1080 movie is '$p'"
frame_rgb "$work/oc.mp4" 2 "$work/dark.rgb"
frame_rgb "$work/rb.mp4" 2 "$work/light.rgb"
/usr/bin/python3 - "$work/dark.rgb" 1280 720 "$work/light.rgb" 1920 1080 <<'PY' || fail "themes"
import sys
def page(path, w, h):  # mean luminance of the title band's right half (the page colour)
    d = open(path, "rb").read()
    px = [d[3 * (y * w + x):3 * (y * w + x) + 3]
          for y in range(2, h // 40) for x in range(w // 2, w - w // 5, 2)]
    return sum(0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2] for p in px) / len(px)
dark, light = page(sys.argv[1], 1280, 720), page(sys.argv[4], 1920, 1080)
print(f"page luminance: dark {dark:.0f}, light {light:.0f}")
assert dark < 60 and light > 200, (dark, light)
PY
regions_drawn "$work/light.rgb" 1920 1080 > "$work/light.regions" || fail "light: $(cat "$work/light.regions")"

# Bad input: exit 2 naming the value.
set +e
"$triax" lesson one-contact --out "$work/bad" --movie "$work/bad.mp4" --size 1920x108 2> "$work/err"; rc=$?
set -e
[ $rc -eq 2 ] || fail "--size 1920x108 exited $rc, not 2"
grep -q "1920x108'" "$work/err" || fail "the --size message does not name the value: $(cat "$work/err")"
set +e
"$triax" lesson one-contact --out "$work/bad" --movie "$work/bad.mp4" --theme sepia 2> "$work/err"; rc=$?
set -e
[ $rc -eq 2 ] && grep -q "sepia" "$work/err" || fail "--theme sepia: exit $rc, $(cat "$work/err")"
set +e
"$triax" lesson --all --movies "$work/bad" --set eta=1 2> "$work/err"; rc=$?
set -e
[ $rc -eq 2 ] && grep -q "LESSON.key=value" "$work/err" || fail "--all --set eta=1: exit $rc"
echo "lesson movies: ok"
