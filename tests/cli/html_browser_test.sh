#!/bin/bash
# The HTML report in a real browser (Debian's chromium-headless-shell, which
# `make deps` installs): it renders without script errors; its DOM holds a
# table of contents, the overview matrix (a row per target, its cells links
# to the target's section), a section, a plot and a bucket table per target,
# one inline SVG per bug's witness and the danger maps; no picture is wider
# than its container (the page's own measure of bounding boxes); the filters
# in the link hide the other implementations, and the bugs of other classes;
# and a screenshot is not blank.
# usage: html_browser_test.sh POLYAUDIT LIBTEST_CONTRACTS
set -u
POLYAUDIT="$1"
CONTRACTS="$2"
source "$(dirname "$0")/lib.sh"
BROWSER="$(command -v chromium-headless-shell || command -v chromium || true)"
if [ -z "$BROWSER" ]; then
  echo "FAIL: no chromium-headless-shell or chromium (run make deps)"
  exit 1
fi
enter_workdir
browse() { timeout 120 "$BROWSER" --headless --no-sandbox --disable-gpu --user-data-dir="$WORK/profile" "$@" 2>browser.err; }

expect "audit writes the HTML report" 1 "wrote HTML report r.html" \
  -- "$POLYAUDIT" audit --impl 'crossing-parity/double' --plugin "$CONTRACTS:planted_clockwise" --cases 4096 \
  --seconds 60 --report r.json --html r.html --quiet
browse --dump-dom --window-size=1280,1600 "file://$WORK/r.html" >dom.html
browse --dump-dom --window-size=1280,1600 "file://$WORK/r.html#impl=plugin:planted-clockwise" >filtered.html
# A class some bugs have and others lack, for the class filter
CLASS="$(python3 -c '
import json, sys
bugs = [b for r in json.load(open(sys.argv[1]))["results"] for b in r["bugs"]]
print(next(c for b in bugs for c in b["classes"] if not all(c in x["classes"] for x in bugs)))' r.json)"
browse --dump-dom --window-size=1280,1600 "file://$WORK/r.html#class=$CLASS" >by-class.html
browse --screenshot="$WORK/shot.png" --window-size=1280,1600 "file://$WORK/r.html"
python3 - r.json dom.html filtered.html shot.png by-class.html "$CLASS" <<'PY' || failures=$((failures + 1))
import json, re, struct, sys, zlib
report = json.load(open(sys.argv[1]))
dom, filtered = open(sys.argv[2]).read(), open(sys.argv[3]).read()
bad = []
def check(ok, what):
    if not ok: bad.append(what)
check('data-ready="1"' in dom, "the page's script did not finish (no data-ready)")
errors = re.search(r'id="script-errors" data-errors="(\d+)"', dom)
check(errors and errors.group(1) == "0", f"script errors: {errors.group(1) if errors else '?'}")
sections = re.findall(r'<section class="target" id="t-\d+" data-impl="([^"]+)"', dom)
check(len(sections) == len(report["results"]), f"{len(sections)} target sections, {len(report['results'])} results")
check(dom.count('<table class="buckets">') == len(report["results"]), "a bucket table per target")
buckets = sum(r["bucket_count"] for r in report["results"])
bugs = sum(len(r["bugs"]) for r in report["results"])
rows = len(re.findall(r'<tr class="bucket"', dom))
pictures = len(re.findall(r'<figure class="witness"><svg', dom))
check(buckets > 0 and rows == buckets, f"{rows} bucket rows, {buckets} buckets")
check(bugs > 0 and pictures == bugs, f"{pictures} witness pictures, {bugs} bugs")
check(len(re.findall(r'<div class="bug" id="bug-', dom)) == bugs, "a block per bug")
check(len(re.findall(r'<figure class="plot"><svg', dom)) == len(report["results"]), "a plot per target")
# The table of contents and the overview matrix: a row per target, every link to a section that exists
ids = set(re.findall(r'<section class="target" id="(t-\d+)"', dom))
check('<nav id="toc">' in dom and all(f'href="#{i}"' in dom.split('</nav>')[0] for i in ids), "the table of contents")
matrix = dom.split('<table id="overview-matrix">')[1].split('</table>')[0] if '<table id="overview-matrix">' in dom else ""
check(len(re.findall(r'<tr class="overview"', matrix)) == len(report["results"]), "an overview row per target")
links = set(re.findall(r'href="#(t-\d+)"', matrix))
check(links and links <= ids and len(ids) == len(report["results"]), f"overview links {sorted(links)}, sections {sorted(ids)}")
for r in report["results"]:
    for cls, n in r["by_class"].items():
        if n and f">{n}</a>" not in matrix: bad.append(f"overview lacks {r['impl']} {cls} {n}"); break
# Every picture fits its container, by the page's own measure of bounding boxes
drawn = re.search(r'<body[^>]*data-pictures="(\d+)"', dom)
over = re.search(r'<body[^>]*data-overflow="(\d+)"', dom)
check(drawn and int(drawn.group(1)) >= pictures and over and over.group(1) == "0",
      f"pictures wider than their container: {over.group(1) if over else '?'} of {drawn.group(1) if drawn else '?'}")
# The class filter: the bugs without the class are hidden, the others shown
by_class, cls = open(sys.argv[5]).read(), sys.argv[6]
blocks = re.findall(r'<div class="bug" id="bug-[0-9a-f]+" data-classes="([^"]*)"( style="display: none;")?', by_class)
check(blocks and all((cls in c.split()) != bool(h) for c, h in blocks), f"the class filter ({cls})")
check(dom.count('<div class="maps">') == len({r["impl"] for r in report["results"]}), "danger maps per implementation")
hidden = re.findall(r'<section class="target" id="t-\d+" data-impl="([^"]+)"[^>]*style="display: none;"', filtered)
check(hidden and all(h != "plugin:planted-clockwise" for h in hidden), f"the filter hid {hidden}")
# The screenshot: a PNG whose pixels are not all one colour, and not nearly all white
png = open(sys.argv[4], "rb").read()
check(png[:8] == b"\x89PNG\r\n\x1a\n", "screenshot is not a PNG")
pos, idat, width, height, colour = 8, b"", 0, 0, 0
while pos < len(png):
    n, kind = struct.unpack(">I4s", png[pos:pos + 8])
    data = png[pos + 8:pos + 8 + n]
    if kind == b"IHDR": width, height, _, colour = struct.unpack(">IIBB", data[:10])
    if kind == b"IDAT": idat += data
    pos += 12 + n
raw = zlib.decompress(idat)
channels = {2: 3, 6: 4}.get(colour, 3)
stride = width * channels + 1
pixels = set()
dark = 0
for y in range(0, height, 8):
    row = raw[y * stride + 1:(y + 1) * stride]  # filtered bytes: enough to tell blank from drawn
    for x in range(0, width * channels, channels * 8):
        px = row[x:x + 3]
        pixels.add(px)
        dark += px != b"\xff\xff\xff" and px != b"\x00\x00\x00"
check(len(pixels) > 8 and dark > 100, f"screenshot looks blank: {len(pixels)} colours, {dark} non-white samples")
for b in bad: print("FAIL html:", b)
print(f"html: {len(sections)} sections, {bugs} bugs, {rows} bucket rows, {pictures} pictures, screenshot {width}x{height}")
sys.exit(1 if bad else 0)
PY
echo "html browser: $pass passed, $failures failed"
[ "$failures" -eq 0 ]
