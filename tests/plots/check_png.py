# check_png.py FIG.png W H: the PNG has that size and is not blank (many distinct colours,
# and plot content beyond the page colour covers a fair share of it).
import sys
import zlib
import struct

path, w, h = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
data = open(path, "rb").read()
if data[:8] != b"\x89PNG\r\n\x1a\n":
    sys.exit("FAIL: %s is not a PNG" % path)
pos, idat, width, height, ctype = 8, b"", 0, 0, 0
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b"IHDR":
        width, height, depth, ctype = struct.unpack(">IIBB", body[:10])
    elif kind == b"IDAT":
        idat += body
    pos += 12 + n
if (width, height) != (w, h):
    sys.exit("FAIL: %s is %dx%d, want %dx%d" % (path, width, height, w, h))
bpp = {2: 3, 6: 4}[ctype]
raw = zlib.decompress(idat)
stride = width * bpp
prev = bytearray(stride)
colours, off_page = set(), 0
page = None
for y in range(height):
    f = raw[y * (stride + 1)]
    line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for i in range(stride):
        a = line[i - bpp] if i >= bpp else 0
        b = prev[i]
        c = prev[i - bpp] if i >= bpp else 0
        if f == 1: line[i] = (line[i] + a) & 255
        elif f == 2: line[i] = (line[i] + b) & 255
        elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    prev = line
    if y % 4:
        continue
    for x in range(0, width, 4):
        px = bytes(line[x * bpp:x * bpp + 3])
        if page is None:
            page = px
        colours.add(px)
        if px != page:
            off_page += 1
share = off_page / float(((height + 3) // 4) * ((width + 3) // 4))
print("%s: %dx%d, %d colours, %.0f %% off the page colour" % (path, width, height, len(colours), 100 * share))
if len(colours) < 20 or share < 0.2:
    sys.exit("FAIL: %s looks blank" % path)
