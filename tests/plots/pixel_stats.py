# pixel_stats.py IMAGE_OR_MOVIE [--frame N] [--crop X,Y,W,H] [--expect KEY OP VALUE ...]
# Decodes one picture (a PNG, or frame N of a movie) with ffmpeg to RGB and prints, for the
# whole of it or a crop: its size, the mean luminance (0-255), the share of pixels off its
# most common colour (the page), the "ink" (below) and the number of distinct colours. Each --expect (e.g.
# "luminance > 200", "off_page > 0.1", "colours >= 50", "corner = 26,28,33") must hold.
import json, subprocess, sys
from collections import Counter

args = sys.argv[1:]
path, frame, crop, expects = args[0], None, None, []
i = 1
while i < len(args):
    if args[i] == "--frame":
        frame = int(args[i + 1]); i += 2
    elif args[i] == "--crop":
        crop = [int(v) for v in args[i + 1].split(",")]; i += 2
    elif args[i] == "--expect":
        expects.append(args[i + 1:i + 4]); i += 4
    else:
        sys.exit("pixel_stats: unknown argument %r" % args[i])

probe = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries",
                        "stream=width,height", "-of", "csv=p=0", path],
                       capture_output=True, text=True, check=True).stdout.split()[0]
w, h = (int(v) for v in probe.split(","))
vf = []
if frame is not None:
    vf.append("select=eq(n\\,%d)" % frame)
if crop:
    vf.append("crop=%d:%d:%d:%d" % (crop[2], crop[3], crop[0], crop[1]))
    w, h = crop[2], crop[3]
cmd = ["ffmpeg", "-v", "error", "-i", path]
if vf:
    cmd += ["-vf", ",".join(vf)]
cmd += ["-frames:v", "1", "-f", "rawvideo", "-pix_fmt", "rgb24", "-"]
raw = subprocess.run(cmd, capture_output=True, check=True).stdout
if len(raw) != w * h * 3:
    sys.exit("pixel_stats: %s: got %d bytes, want %dx%dx3" % (path, len(raw), w, h))
counts = Counter(raw[k:k + 3] for k in range(0, len(raw), 3))
page, page_n = counts.most_common(1)[0]
# Luminance of every 7th pixel; "ink": the share of those more than 40 off the median (the
# page), which a movie's compression noise does not reach and a blank region does not have.
lums = sorted(0.2126 * raw[k] + 0.7152 * raw[k + 1] + 0.0722 * raw[k + 2]
              for k in range(0, len(raw), 3 * 7))
lum = sum(lums) / len(lums)
median = lums[len(lums) // 2]
ink = sum(1 for v in lums if abs(v - median) > 40) / len(lums)
stats = {"width": w, "height": h, "luminance": round(lum, 1), "ink": round(ink, 4),
         "off_page": round(1 - page_n / (w * h), 4), "colours": len(counts),
         "page": ",".join(str(c) for c in page), "corner": ",".join(str(c) for c in raw[0:3])}
where = path + ("" if frame is None else " frame %d" % frame) + ("" if not crop else " crop %s" % crop)
print("%s: %s" % (where, json.dumps(stats)))
ops = {">": lambda a, b: a > b, ">=": lambda a, b: a >= b, "<": lambda a, b: a < b,
       "<=": lambda a, b: a <= b}
bad = []
for key, op, value in expects:
    got = stats[key]
    if op == "=":
        ok = str(got) == value
    elif op == "~":  # colours within 2 per channel
        ok = all(abs(int(a) - int(b)) <= 2 for a, b in zip(str(got).split(","), value.split(",")))
    else:
        ok = ops[op](float(got), float(value))
    if not ok:
        bad.append("%s %s %s (got %s)" % (key, op, value, got))
if bad:
    sys.exit("FAIL: %s: %s" % (where, "; ".join(bad)))
