# The README stays a newcomer's page that works: at most 200 lines; every `triax SUB ...` and
# `triax-studio ...` line of its code blocks (and of docs/'s) parses (`--help` of that
# command exits 0 and lists every option the line uses); the quick-start targets exist (`make -n run`,
# `make -n test`); every page under docs/ is linked from it and every relative link of the
# README and of docs/ leads to a file; `triax --help` lists each subcommand on one line.
source "$(dirname "$0")/common.sh"
unset DISPLAY
studio="$(dirname "$triax")/triax-studio"
[ -x "$studio" ] || studio=""  # a build without the GUI (-DTRIAX_BUILD_STUDIO=OFF)

lines=$(wc -l <"$src/README.md")
[ "$lines" -le 200 ] || fail "README.md has $lines lines (at most 200)"

for target in run test; do
  make -n -C "$src" "$target" >"$work/make_$target.txt" 2>&1 ||
    fail "make -n $target: $(tail -3 "$work/make_$target.txt")"
done

# The command lines of the code blocks, one per line (continuations joined, comments
# dropped), as: FILE PROGRAM SUBCOMMAND OPTION...
/usr/bin/python3 - "$src" >"$work/commands.txt" <<'PY'
import glob, os, re, shlex, sys
src = sys.argv[1]
pages = ["README.md"] + sorted(os.path.relpath(p, src) for p in
                               glob.glob(os.path.join(src, "docs", "**", "*.md"), recursive=True))
def commands(page, text):
    for block in re.findall(r"^```[a-z]*\n(.*?)^```", text, re.S | re.M):
        for line in block.replace("\\\n", " ").splitlines():
            line = re.sub(r"\s#\s.*$", "", line).strip()
            words = line.split()
            while words[:1] in (["time"], ["srun"]):
                words = words[1:]
            if words[:1] == ["mpirun"]:  # mpirun -n N triax ...
                words = words[3:]
            if not words or words[0].rsplit("/", 1)[-1] not in ("triax", "triax-studio"):
                continue  # not a command of ours (make, a layout line)
            try:
                words = shlex.split(" ".join(words))
            except ValueError:
                sys.exit("%s: cannot split %r" % (page, line))
            prog = words[0].rsplit("/", 1)[-1]
            if prog == "triax":
                if len(words) < 2 or words[1].startswith("-"):
                    sys.exit("%s: no subcommand in %r" % (page, line))
                sub, rest = words[1], words[2:]
            else:
                sub, rest = "-", words[1:]
            yield prog, sub, [w.split("=", 1)[0] for w in rest if w.startswith("-") and w != "-"]
for page in pages:
    for prog, sub, opts in commands(page, open(os.path.join(src, page)).read()):
        print(page, prog, sub, *opts)
PY
n=$(grep -c "^README.md " "$work/commands.txt" || true)
[ "$n" -ge 10 ] || fail "only $n command lines found in README.md's code blocks"
checked=0
while read -r page prog sub opts; do
  if [ "$prog" = triax-studio ]; then
    [ -n "$studio" ] || { echo "skip (no studio built): triax-studio $opts"; continue; }
    help_cmd=("$studio" --help)
  else
    help_cmd=("$triax" "$sub" --help)
  fi
  "${help_cmd[@]}" >"$work/help.txt" 2>&1 || fail "'${help_cmd[*]}' exits $?"
  for o in $opts; do
    grep -qE -- "(^|[^A-Za-z0-9_-])$o([^A-Za-z0-9_-]|$)" "$work/help.txt" ||
      fail "$page: '$prog $sub' uses $o, which '${help_cmd[*]}' does not list"
  done
  checked=$((checked + 1))
done <"$work/commands.txt"
echo "README.md and docs/: $checked command lines parse"

# Links: every docs page from the README; every relative link to an existing file.
/usr/bin/python3 - "$src" <<'PY' || fail "links"
import os, re, sys
src = sys.argv[1]
def links(path):
    text = open(path).read()
    text = re.sub(r"^```.*?^```", "", text, flags=re.S | re.M)
    return [l.split("#", 1)[0] for l in re.findall(r"\]\(([^)\s]+)\)", text)
            if not re.match(r"[a-z]+:", l) and not l.startswith("#")]
readme = os.path.join(src, "README.md")
linked = {os.path.normpath(os.path.join(src, l)) for l in links(readme)}
pages = []
for root, _, files in os.walk(os.path.join(src, "docs")):
    pages += [os.path.normpath(os.path.join(root, f)) for f in files if f.endswith(".md")]
bad = [os.path.relpath(p, src) for p in sorted(pages) if p not in linked]
if bad:
    sys.exit("FAIL: docs pages not linked from README.md: " + ", ".join(bad))
for page in [readme] + pages:
    for l in links(page):
        if not os.path.exists(os.path.join(os.path.dirname(page), l)):
            sys.exit("FAIL: %s links to %s, which does not exist" % (os.path.relpath(page, src), l))
print("links: %d docs pages, all linked from README.md; every relative link exists" % len(pages))
PY

# `triax --help`: one line per subcommand (name and summary), none wrapped or continued.
"$triax" --help >"$work/top_help.txt" || fail "triax --help exits $?"
/usr/bin/python3 - "$work/top_help.txt" <<'PY' || fail "triax --help: $(cat "$work/top_help.txt")"
import re, sys
lines = open(sys.argv[1]).read().splitlines()
start = lines.index("Subcommands:") + 1
entries = []
for line in lines[start:]:
    if not line.strip():
        break
    if not re.match(r"^  [a-z]+ +\S", line):
        sys.exit("FAIL: not a one-line subcommand entry: %r" % line)
    if len(line) > 100:
        sys.exit("FAIL: subcommand line over 100 columns: %r" % line)
    entries.append(line.split()[0])
want = {"run", "series", "sweep", "calibrate", "resume", "plot", "render", "lesson", "bench",
        "config"}
if not want <= set(entries):
    sys.exit("FAIL: triax --help lists %s, misses %s" % (entries, sorted(want - set(entries))))
print("triax --help: %d subcommands, one line each" % len(entries))
PY
echo "readme_commands: ok"
