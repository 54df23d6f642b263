#!/usr/bin/env bash
# --plot FILE.svg / FILE.html of dmo optimize and dmo quality: refused paths
# before any work, SVG that parses as XML with the expected charts and the
# numbers of the report, HTML pages that reference nothing outside
# themselves, keep their 3D view within its triangle budget, and render
# without a script error in headless Chromium (exit 77 when Chromium is
# missing, after the checks that need no browser).
set -u
DMO="$1"
ROOT="$2"
PYTHON="${3:-python3}"  # with xml.etree and json (Debian's python3)
DATA="$ROOT/data"
T="$(mktemp -d)"
trap 'rm -rf "$T"' EXIT
fails=0
check() {  # check NAME EXPECTED_RC CMD...
    local name="$1" want="$2"
    shift 2
    "$@" >"$T/out.txt" 2>"$T/err.txt"
    local rc=$?
    if [ "$rc" -ne "$want" ]; then
        echo "FAIL $name: exit $rc, expected $want"; cat "$T/err.txt"; fails=$((fails + 1))
    else
        echo "ok   $name"
    fi
}
check_error() {  # check_error NAME EXPECTED_RC TEXT CMD...: the message also contains TEXT
    local name="$1" want="$2" text="$3"
    shift 3
    check "$name" "$want" "$@"
    grep -qF -- "$text" "$T/err.txt" || { echo "FAIL $name: message does not say '$text'"; cat "$T/err.txt"; fails=$((fails + 1)); }
}

CUBE="$DATA/cube_tet.msh"
H="$DATA/hemisphere.off"

# Refused before the work: nothing is written.
check_error plot-extension 2 "--plot '$T/p.png': name a file ending in .svg" "$DMO" optimize "$H" -o "$T/early.off" --plot "$T/p.png"
check_error plot-no-extension 2 "--plot '$T/p'" "$DMO" quality "$H" --plot "$T/p"
check_error plot-no-dir 2 "--plot '$T/no/such/p.svg': directory '$T/no/such' does not exist" "$DMO" optimize "$H" -o "$T/early.off" --plot "$T/no/such/p.svg"
mkdir "$T/dir.svg"
check_error plot-directory 2 "--plot '$T/dir.svg' is a directory" "$DMO" optimize "$H" -o "$T/early.off" --plot "$T/dir.svg"
check_error plot-is-output 2 "is also written as" "$DMO" optimize "$H" -o "$T/early.html" --output-format off --plot "$T/early.html"
check_error plot-is-report 2 "is also written as" "$DMO" optimize "$H" -o "$T/early.off" --report "$T/r.html" --plot "$T/./r.html"
cp "$H" "$T/mesh.html"
sum_before=$(sha256sum "$T/mesh.html")
check_error plot-is-input 2 "is the input file" "$DMO" quality "$T/mesh.html" --format off --plot "$T/./mesh.html"
[ "$(sha256sum "$T/mesh.html")" = "$sum_before" ] || { echo "FAIL plot-is-input: input changed"; fails=$((fails + 1)); }
for f in early.off early.html r.html p.png; do
    [ -e "$T/$f" ] && { echo "FAIL refused plot: $f written"; fails=$((fails + 1)); }
done

# A tet mesh and a surface mesh (whose name needs escaping in XML and HTML), optimised.
check optimize-tet-html 0 "$DMO" optimize "$CUBE" -o "$T/tet.vtk" --iterations 4 -q --plot "$T/tet.html" --report "$T/tet.json"
check optimize-tet-svg 0 "$DMO" optimize "$CUBE" -o "$T/tet2.vtk" --iterations 4 -q --plot "$T/tet.svg"
cmp -s "$T/tet.vtk" "$T/tet2.vtk" || { echo "FAIL plot: the output mesh depends on --plot"; fails=$((fails + 1)); }
S="$T/hemi & <sphere> 'x'.off"
cp "$H" "$S"
check optimize-surface-html 0 "$DMO" optimize "$S" -o "$T/surface.off" --iterations 3 --plot "$T/surface.html" --report "$T/surface.json"
grep -qxF "wrote $T/surface.html" "$T/out.txt" || { echo "FAIL optimize-surface-html: 'wrote' not said"; fails=$((fails + 1)); }
check optimize-surface-svg 0 "$DMO" optimize "$S" -o "$T/surface.off" --iterations 3 -q --plot "$T/s&<>.svg"
check quality-svg 0 "$DMO" quality "$CUBE" --plot "$T/quality.svg" --worst 30
"$DMO" quality "$CUBE" --json >"$T/quality.json"
# A planar fan: 12000 thin triangles around one vertex, 12000 quads around them. The
# rings around its worst triangles hold more than the 3D view's triangle budget.
"$PYTHON" - "$T/fan.off" <<'PY'
import math, sys
n = 12000
pts = [(0.0, 0.0)] + [(r * math.cos(2 * math.pi * i / n), r * math.sin(2 * math.pi * i / n)) for r in (1.0, 1.001) for i in range(n)]
faces = [(0, 1 + i, 1 + (i + 1) % n) for i in range(n)] + [(1 + i, 1 + n + i, 1 + n + (i + 1) % n, 1 + (i + 1) % n) for i in range(n)]
with open(sys.argv[1], "w") as f:
    f.write(f"OFF\n{len(pts)} {len(faces)} 0\n")
    f.writelines(f"{x:.9f} {y:.9f} 0\n" for x, y in pts)
    f.writelines(f"{len(c)} {' '.join(map(str, c))}\n" for c in faces)
PY
check quality-fan-html 0 "$DMO" quality "$T/fan.off" --plot "$T/fan.html"
# Hexahedra (a jittered 4x4x4 block) and a quad surface in 3D (a cylinder): the other element kinds.
"$PYTHON" - "$T/hex.vtk" "$T/quads.off" <<'PY'
import math, random, sys
random.seed(5)
n = 5
idx = lambda i, j, k: i + n * (j + n * k)
jitter = lambda i: 0.0 if i in (0, n - 1) else random.uniform(-0.25, 0.25)
pts = [(i + jitter(i), j + jitter(j), k + jitter(k)) for k in range(n) for j in range(n) for i in range(n)]
hexes = [(idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k), idx(i, j + 1, k),
          idx(i, j, k + 1), idx(i + 1, j, k + 1), idx(i + 1, j + 1, k + 1), idx(i, j + 1, k + 1))
         for k in range(n - 1) for j in range(n - 1) for i in range(n - 1)]
with open(sys.argv[1], "w") as f:
    f.write(f"# vtk DataFile Version 3.0\nhexes\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS {len(pts)} double\n")
    f.writelines(f"{x} {y} {z}\n" for x, y, z in pts)
    f.write(f"CELLS {len(hexes)} {9 * len(hexes)}\n")
    f.writelines("8 " + " ".join(map(str, h)) + "\n" for h in hexes)
    f.write(f"CELL_TYPES {len(hexes)}\n" + "12\n" * len(hexes))
around, rows = 24, 10
pts = [(math.cos(2 * math.pi * (a + 0.3 * random.random()) / around), math.sin(2 * math.pi * a / around), h + 0.3 * random.random())
       for h in range(rows + 1) for a in range(around)]
quads = [(h * around + a, h * around + (a + 1) % around, (h + 1) * around + (a + 1) % around, (h + 1) * around + a)
         for h in range(rows) for a in range(around)]
with open(sys.argv[2], "w") as f:
    f.write(f"OFF\n{len(pts)} {len(quads)} 0\n")
    f.writelines(f"{x:.9f} {y:.9f} {z:.9f}\n" for x, y, z in pts)
    f.writelines("4 " + " ".join(map(str, q)) + "\n" for q in quads)
PY
check quality-hex-html 0 "$DMO" quality "$T/hex.vtk" --plot "$T/hex.html"
check optimize-quads-html 0 "$DMO" optimize "$T/quads.off" -o "$T/quads_out.off" --iterations 3 -q --plot "$T/quads.html"
ls -a "$T" | grep -q '\.tmp' && { echo "FAIL plot: temporary file left behind"; fails=$((fails + 1)); }

"$PYTHON" - "$T" "$S" <<'PY' || fails=$((fails + 1))
import json, os, re, sys
import xml.etree.ElementTree as ET
T, surface_input = sys.argv[1:3]
NS = "{http://www.w3.org/2000/svg}"
failed = []
def expect(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failed.append(what)

def groups(root):
    return {g.get("id"): g for g in root.iter(NS + "g") if g.get("id")}

def check_svg(path, name, report=None, quality=None, rows=20, title=None):
    root = ET.parse(path).getroot()
    g = groups(root)
    want = {"summary", "histogram", "sorted-quality", "worst-elements"} | ({"sweeps"} if report else set())
    expect(root.tag == NS + "svg" and want <= set(g), f"{name}: an SVG with {sorted(want)} (has {sorted(g)})")
    if not report:
        expect("sweeps" not in g, f"{name}: no sweeps chart without an optimisation")
    if title:
        expect(root.find(NS + "title").text == title, f"{name}: the title names the input as given")
    series = ["before", "after"] if report else ["current"]
    stats = {"before": report["before"], "after": report["after"]} if report else {"current": quality}
    for s in series:
        # Each bar's tooltip gives its count: together the series' elements, bin by bin the report's histogram.
        bars = [b for b in g["histogram"].iter(NS + "g") if b.get("class") == s]
        counts = [int(re.match(r"\S+: (\d+) elements", t.text).group(1)) for t in bars[0].iter(NS + "title")] if bars else []
        expect(sum(counts) == stats[s]["count"], f"{name}: {s} histogram bars hold its {stats[s]['count']} elements (got {sum(counts)})")
        line = [p for p in g["sorted-quality"].iter(NS + "polyline") if p.get("class") == s]
        expect(len(line) == 1 and len(line[0].get("points").split()) > 10, f"{name}: a sorted-quality curve for {s}")
    if report:
        for k in ("minimum", "mean"):
            line = [p for p in g["sweeps"].iter(NS + "polyline") if p.get("class") == k]
            points = len(line[0].get("points").split()) if line else 0
            expect(points == len(report["history"]) + 1, f"{name}: {k} per sweep, input and {len(report['history'])} sweeps (got {points})")
    table = [r for r in g["worst-elements"].iter(NS + "g") if r.get("class") == "row"]
    expect(len(table) == rows, f"{name}: {rows} worst elements listed (got {len(table)})")
    worst = stats[series[-1]]["min"]
    cells = [t.text for t in table[0].iter(NS + "text")] if table else []
    expect(len(cells) >= 5 and cells[0] == "1" and cells[4] == f"{worst:.6f}", f"{name}: the worst element has the minimum quality {worst:.6f} ({cells})")

def page_data(path):
    html = open(path, encoding="utf-8").read()
    return html, json.loads(re.search(r'<script type="application/json" id="dmo-data">(.*?)</script>', html, re.S).group(1))

def check_html(path, name, report=None, quality=None):
    html, d = page_data(path)
    # Self-contained: no file, script, style or font is fetched (the SVG namespace is a name, not a fetch).
    external = re.findall(r"\b(?:src|href)\s*=|url\((?!#)|@import|https?://(?!www\.w3\.org/2000/svg)", html)
    expect(not external, f"{name}: nothing outside the page is referenced ({external[:3]})")
    expect(html.count("<script") == 2 and 'id="histogram-linear"' in html, f"{name}: the plots inline, the data and the viewer script")
    n = len(d["types"])
    per = {2: 3, 3: 4, 4: 4, 5: 8, 6: 6, 7: 5}
    expect(n > 0 and len(d["ring"]) == len(d["q"]) == len(d["ids"]) == len(d["tags"]) == n, f"{name}: {n} elements in the 3D view")
    expect(sum(per[t] for t in d["types"]) == len(d["nodes"]) and max(d["nodes"]) < len(d["points"]) // 3,
           f"{name}: element nodes within the {len(d['points']) // 3} vertices shown")
    faces = {2: 1, 3: 2, 4: 4, 5: 12, 6: 8, 7: 6}
    expect(sum(faces[t] for t in d["types"]) == d["triangles"] <= 20000, f"{name}: {d['triangles']} triangles, within 20000")
    expect(d["ring"] == sorted(d["ring"]) and d["ring"][:d["seeds"]] == [0] * d["seeds"] and d["seeds"] == min(5, n),
           f"{name}: the worst elements first, then ring by ring")
    worst = (report["after"] if report else quality)["min"]
    expect(abs(d["q"][0] - worst) <= 1e-6 * max(1, abs(worst)), f"{name}: the first element is the worst ({d['q'][0]} vs {worst})")
    if report:
        expect(len(d["points_before"]) == len(d["points"]) and len(d["q_before"]) == n and d["points_before"] != d["points"],
               f"{name}: the input positions and qualities for the before view")
    return d

tet = json.load(open(f"{T}/tet.json"))
surface = json.load(open(f"{T}/surface.json"))
quality = json.load(open(f"{T}/quality.json"))
check_svg(f"{T}/tet.svg", "tet.svg", report=tet, title=f"dmo optimize: {tet['input']}")
check_svg(f"{T}/s&<>.svg", "surface.svg", report=surface, title=f"dmo optimize: {surface_input}")
check_svg(f"{T}/quality.svg", "quality.svg", quality=quality, rows=30)
d = check_html(f"{T}/tet.html", "tet.html", report=tet)
expect(d["volume"] and set(d["types"]) == {4}, "tet.html: a volume of tetrahedra")
check_html(f"{T}/surface.html", "surface.html", report=surface)
expect("<title>dmo optimize: " + surface_input.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace("'", "&apos;") + "</title>"
       in open(f"{T}/surface.html").read(), "surface.html: the title escaped")
html, d = page_data(f"{T}/fan.html")
expect(d["truncated"] and 19000 < d["triangles"] <= 20000 and set(d["types"]) == {2, 3} and d["planar"],
       f"fan.html: the last ring cut to the budget ({d['triangles']} triangles of triangles and quads)")
d = page_data(f"{T}/hex.html")[1]
expect(d["volume"] and set(d["types"]) == {5} and "points_before" not in d, "hex.html: a volume of hexahedra, no before view")
d = page_data(f"{T}/quads.html")[1]
expect(not d["volume"] and not d["planar"] and set(d["types"]) == {3} and "points_before" in d, "quads.html: a quad surface in 3D")
sys.exit(1 if failed else 0)
PY

# The pages render in a headless browser without a script error.
CHROMIUM="${DMO_CHROMIUM:-$(command -v chromium || command -v chromium-browser || command -v google-chrome || true)}"
if [ -z "$CHROMIUM" ]; then
    echo "$fails failure(s); Chromium not found: the pages were not rendered"
    [ "$fails" -eq 0 ] && exit 77
    exit 1
fi
# One browser start for all pages: a page of frames reads each frame's
# result (file:// pages may read each other with --allow-file-access-from-files).
pages="tet surface fan hex quads"
{
    echo '<!DOCTYPE html><html><body>'
    for page in $pages; do echo "<iframe src=\"$page.html\" width=\"900\" height=\"600\"></iframe>"; done
    cat <<'HTML'
<script>
window.addEventListener('load', function () {
  document.querySelectorAll('iframe').forEach(function (frame, i) {
    var result;
    try {
      var body = frame.contentDocument.body;
      result = body.getAttribute('data-render') + ' ' + body.getAttribute('data-faces');
    } catch (error) { result = 'unreadable: ' + error; }
    document.body.setAttribute('data-page' + i, result);
  });
});
</script></body></html>
HTML
} >"$T/pages.html"
timeout 90 "$CHROMIUM" --headless=new --disable-gpu --no-sandbox --allow-file-access-from-files --user-data-dir="$T/chromium" \
    --no-first-run --dump-dom "file://$T/pages.html" >"$T/dom.html" 2>"$T/chromium.txt"
body=$(grep -o '<body[^>]*>' "$T/dom.html" | head -1)
i=0
for page in $pages; do
    result=$(sed -n "s/.* data-page$i=\"\([^\"]*\)\".*/\1/p" <<<"$body")
    if [[ $result =~ ^ok\ ([0-9]+)$ ]] && [ "${BASH_REMATCH[1]}" -gt 0 ]; then
        echo "ok   $page.html rendered (${BASH_REMATCH[1]} faces)"
    else
        echo "FAIL $page.html: ${result:-not rendered} ${body:-$(tail -3 "$T/chromium.txt")}"; fails=$((fails + 1))
    fi
    i=$((i + 1))
done
echo "$fails failure(s)"
[ "$fails" -eq 0 ]
