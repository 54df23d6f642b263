#!/usr/bin/env bash
# bench/run_surface_peers.sh: dmo against CGAL and MeshLab surface smoothers on CAD meshes with
# sharp edges (the comparison of issue 3).
#
# Usage (from the repository root):
#   bench/run_surface_peers.sh [--threads N] [--out DIR] [--dmo PATH] [MESH ...]
#
#   --threads N  dmo --threads (default: dmo's default, all hardware threads)
#   --out DIR    where outputs, reports, logs and rows.tsv go (default out/surface_peers)
#   --dmo PATH   the dmo executable (default: $DMO, else the first of build/{release,bench,ci,debug}/apps/dmo)
#   MESH ...     file names under ../shared/meshes, or paths (default: fandisk_aimatshape.off
#                joint.obj input_wheel.off rocker-arm.off)
#
# Needs ../shared/meshes and ../shared/peers: measure.py, geomcheck.py, convert.py, run_cgal.sh
# (builds cgal_smooth on first use: libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev libboost-dev
# cmake g++, and libceres-dev for CGAL's area smoothing) and run_meshlab.sh (meshlab xvfb xauth).
# The peers are only run as external programs. A missing peer or mesh is skipped with a message.
# Peer builds go where ../shared/peers/_common.sh puts them ($PEERS_BUILD if set).
#
# Per mesh IN it runs (all outputs are OFF, same vertices and connectivity as IN)
#   dmo optimize IN -o OUT.off --report R.json                     (dmo's defaults)
#   run_cgal.sh PIN OUT.off --method angle_area --iters 10 --features 40 --no-flips
#   run_cgal.sh PIN OUT.off --method tangential --iters 10 --features 40
#   run_cgal.sh PIN OUT.off --method tangential --iters 10        (no constraints)
#   run_meshlab.sh PIN OUT.off taubin                              (λ 0.5, μ -0.53, 10 steps)
# PIN is IN for .off inputs; anything else is first converted with convert.py to OUTDIR/STEM_input.off
# (same vertices and triangles in the same order): CGAL 5.5's OBJ reader rejects any statement it
# does not know (joint.obj has Directional's "sm" and "c" lines), and Debian's meshlabserver
# 2020.09 aborts on every OBJ file (vcg import_obj.h assertion).
#
# Every output is measured against IN with
#   /usr/bin/python3 ../shared/peers/measure.py OUT --ref IN --compact
#   /usr/bin/python3 ../shared/peers/geomcheck.py OUT IN --feature-angle 40
# Columns: min q / mean q (triangle mean ratio 4√3A/Σl²), H/diag (two-sided Hausdorff over the
# input's bounding-box diagonal), relV (enclosed volume new/input), flipped (faces whose normal
# flipped; "conn!=" if the connectivity changed), corners moved (corners whose coordinates are
# not bit-identical / corners, with geomcheck's corner definition at 40°, and the largest corner
# displacement over the diagonal), max feature dev (geomcheck's max distance of a moved feature
# vertex from the input feature polylines over the diagonal, and how many feature vertices are
# more than 1e-3 away), seconds (wall time of the tool's own command: the whole dmo CLI; the
# peer programs under /usr/bin/time -v, without format conversions; MeshLab's includes
# xvfb-run and meshlabserver start-up).
# A second table checks the issue-3 conditions for dmo: corners bit-identical, feature vertices
# within 1e-3, H within 2e-3, and min q at least that of every peer row that is within 2e-3.
set -euo pipefail

. "$(dirname "$0")/common.sh"

OUTDIR=out/surface_peers
FEATURE_ANGLE=40
parse_common_args '2,42p' "$@"
[ ${#LIST[@]} -gt 0 ] || LIST=(fandisk_aimatshape.off joint.obj input_wheel.off rocker-arm.off)

[ -d "$MESHES" ] || die "$MESHES not found (the shared meshes are needed)"
[ -x "$PY" ] || die "$PY not found"
for f in measure.py geomcheck.py convert.py; do
  [ -f "$PEERS/$f" ] || die "$PEERS/$f not found (needed to measure every output)"
done
"$PY" -c 'import numpy, scipy' 2>/dev/null || die "$PY lacks numpy/scipy (apt-get install -y python3-numpy python3-scipy)"
[ -x /usr/bin/time ] || die "/usr/bin/time not found (apt-get install -y time)"

find_dmo

HAVE_CGAL=1
if [ ! -x "$PEERS/run_cgal.sh" ]; then
  note "$PEERS/run_cgal.sh missing: skipping CGAL"; HAVE_CGAL=0
elif [ ! -f /usr/include/CGAL/Surface_mesh.h ] || ! command -v cmake >/dev/null 2>&1 || ! command -v g++ >/dev/null 2>&1; then
  note "CGAL or the compiler is not installed (apt-get install -y libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev libboost-dev libceres-dev cmake g++): skipping CGAL"
  HAVE_CGAL=0
fi
HAVE_MESHLAB=1
if [ ! -x "$PEERS/run_meshlab.sh" ]; then
  note "$PEERS/run_meshlab.sh missing: skipping MeshLab"; HAVE_MESHLAB=0
elif ! command -v meshlabserver >/dev/null 2>&1 || ! command -v xvfb-run >/dev/null 2>&1; then
  note "meshlabserver or xvfb-run not found (apt-get install -y meshlab xvfb xauth): skipping MeshLab"
  HAVE_MESHLAB=0
fi

mkdir -p "$OUTDIR"
ROWS="$OUTDIR/rows.tsv"
: > "$ROWS"

elapsed_of_time_v() {  # seconds from /usr/bin/time -v's "Elapsed (wall clock) time (h:mm:ss or m:ss): ..."
  awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, p, ":"); s = 0; for (i = 1; i <= n; i++) s = s * 60 + p[i]; printf "%.3f", s }' "$1"
}

# Counts that geomcheck.py only reports as maxima: corners not bit-identical, feature vertices more
# than 1e-3·diag from the input feature polylines. Same definitions as geomcheck.py (40° dihedral
# features plus boundary/non-manifold edges; corners: feature degree != 2, or the polyline turns by
# more than the angle). Reads two OFF files with the same vertex order.
# counts OUT.off REF.off -> "n_corners<TAB>n_corners_moved<TAB>n_feature_vertices<TAB>n_feature_off_1e-3"
counts() {
  "$PY" - "$1" "$2" "$FEATURE_ANGLE" <<'EOF'
import sys
import numpy as np

def read_off(path):
    tok = open(path).read().split("\n")
    lines = [l.split("#")[0].split() for l in tok]
    lines = [l for l in lines if l]
    head = lines[0]
    if head[0].upper().endswith("OFF") and len(head) == 1:
        lines = lines[1:]
    elif head[0].upper().endswith("OFF"):
        lines = [head[1:]] + lines[1:]
    nv, nf = int(lines[0][0]), int(lines[0][1])
    P = np.array([[float(x) for x in l[:3]] for l in lines[1:1 + nv]])
    F = []
    for l in lines[1 + nv:1 + nv + nf]:
        k = int(l[0]); ids = [int(x) for x in l[1:1 + k]]
        F += [[ids[0], ids[i], ids[i + 1]] for i in range(1, k - 1)]
    return P, np.array(F, dtype=np.int64)

P1, _ = read_off(sys.argv[1])
P0, F = read_off(sys.argv[2])
ang = float(sys.argv[3])
cos_t = np.cos(np.radians(ang))
diag = np.linalg.norm(P0.max(0) - P0.min(0))
n = np.cross(P0[F[:, 1]] - P0[F[:, 0]], P0[F[:, 2]] - P0[F[:, 0]])
n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
E = np.sort(np.vstack([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
fid = np.tile(np.arange(len(F)), 3)
key, inv, cnt = np.unique(E, axis=0, return_inverse=True, return_counts=True)
inv = inv.ravel()
order = np.argsort(inv, kind="stable")
first = np.searchsorted(inv[order], np.arange(len(key)))
f0 = fid[order][first]
f1 = fid[order][np.minimum(first + 1, len(order) - 1)]
dot = np.einsum("ij,ij->i", n[f0], n[f1])
FE = key[(cnt != 2) | ((cnt == 2) & (dot < cos_t))]
moved = np.any(P1 != P0, axis=1)
if len(FE) == 0:
    print("0\t0\t0\t0"); sys.exit(0)
deg = np.bincount(FE.ravel(), minlength=len(P0))
corner = (deg > 0) & (deg != 2)
nb = {}
for a, b in FE:
    nb.setdefault(a, []).append(b); nb.setdefault(b, []).append(a)
for v, l in nb.items():
    if len(l) == 2:
        u1, u2 = P0[v] - P0[l[0]], P0[l[1]] - P0[v]
        if np.dot(u1, u2) / max(np.linalg.norm(u1) * np.linalg.norm(u2), 1e-300) < cos_t:
            corner[v] = True
fv = np.nonzero(deg > 0)[0]
a, b = P0[FE[:, 0]], P0[FE[:, 1]]
ab = b - a
abab = np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300)
off = 0
for v in fv[moved[fv]]:
    t = np.clip(np.einsum("ij,ij->i", P1[v] - a, ab) / abab, 0, 1)
    d = np.linalg.norm(a + t[:, None] * ab - P1[v], axis=1).min() / diag
    off += d > 1e-3
print("%d\t%d\t%d\t%d" % (corner.sum(), (corner & moved).sum(), len(fv), off))
EOF
}

# assess OUT IN PIN -> one TSV fragment: min mean H relV flipped corners featdev
assess() {
  local out="$1" in="$2" pin="$3" base="${1%.*}" m g c
  m="$($PY "$PEERS/measure.py" "$out" --ref "$in" --compact 2> "$base.measure.err" | tail -n 1)" || { note "measure.py failed on $out (see $base.measure.err)"; return 1; }
  printf '%s\n' "$m" > "$base.measure.json"
  g="$($PY "$PEERS/geomcheck.py" "$out" "$in" --feature-angle "$FEATURE_ANGLE" 2> "$base.geom.err" | tail -n 1)" || { note "geomcheck.py failed on $out (see $base.geom.err)"; return 1; }
  printf '%s\n' "$g" > "$base.geom.json"
  c="$(counts "$out" "$pin" 2> "$base.counts.err")" || { note "corner/feature counts failed on $out (see $base.counts.err)"; c="-	-	-	-"; }
  $PY - "$base.measure.json" "$base.geom.json" "$c" <<'EOF'
import json, sys
m = json.load(open(sys.argv[1])); g = json.load(open(sys.argv[2]))
nc, ncm, nfv, noff = sys.argv[3].split("\t")
q, r = m["quality"], m.get("ref", {})
H = r.get("hausdorff_rel"); rv = r.get("relative_volume")
if r.get("same_connectivity"):
    fl = str(r.get("n_faces_normal_flipped_vs_ref", "-"))
else:
    fl = "conn!="
if "error" in g:
    corners = feat = g["error"]
else:
    if nc != "-" and int(nc) != g.get("n_corners", 0):
        print("run_surface_peers.sh: corner count %s differs from geomcheck's %s" % (nc, g.get("n_corners")), file=sys.stderr)
    corners = "%s/%d" % (ncm, g.get("n_corners", 0))
    if g.get("max_disp_corners_rel", 0) > 0:
        corners += " (max %.2e)" % g["max_disp_corners_rel"]
    fd = g.get("max_feature_vertex_off_polyline_rel")
    feat = "-" if fd is None else "%.2e" % fd
    if fd is not None and noff != "-" and int(noff) > 0:
        feat += " (%s/%s > 1e-3)" % (noff, nfv)
print("\t".join(["%.4f" % q["min"], "%.4f" % q["mean"],
                 "-" if H is None else "%.2e" % H, "-" if rv is None else "%.5f" % rv,
                 fl, corners, feat]))
EOF
}

row() { printf '%s\t%s\t%s\t%s\n' "$1" "$2" "$3" "$4" >> "$ROWS"; }   # MESH TOOL ASSESSMENT SECONDS
failed_row() { row "$1" "$2" "failed	-	-	-	-	-	-" -; }

for m in "${LIST[@]}"; do
  if [ -f "$m" ]; then in="$m"; else in="$MESHES/$m"; fi
  if [ ! -f "$in" ]; then note "mesh $in not found: skipping"; continue; fi
  name="$(basename "$in")"; stem="${name%.*}"; ext="${name##*.}"
  note "== $name"

  # input quality
  if ! j="$($PY "$PEERS/measure.py" "$in" --no-deviation --compact 2> "$OUTDIR/${stem}_input.measure.err" | tail -n 1)"; then
    note "measure.py failed on $in (see $OUTDIR/${stem}_input.measure.err): skipping"; continue
  fi
  row "$name" input "$(printf '%s\n' "$j" | $PY -c 'import json,sys; q=json.load(sys.stdin)["quality"]; print("%.4f\t%.4f\t-\t-\t-\t-\t-" % (q["min"], q["mean"]))')" -

  # the peers' input (and the reference for the counts): an OFF with the same vertices and triangles
  if [ "${ext,,}" = off ]; then pin="$in"
  else
    pin="$OUTDIR/${stem}_input.off"
    $PY "$PEERS/convert.py" "$in" "$pin" || { note "convert.py failed on $in: skipping"; continue; }
  fi

  # dmo, defaults
  out="$OUTDIR/${stem}_dmo.off"; tf="$OUTDIR/${stem}_dmo.time"
  args=(optimize "$in" -o "$out" --report "$OUTDIR/${stem}_dmo.json")
  [ -n "$THREADS" ] && args+=(--threads "$THREADS")
  if /usr/bin/time -v -o "$tf" "$DMO_BIN" "${args[@]}" > "$OUTDIR/${stem}_dmo.log" 2>&1; then
    if a="$(assess "$out" "$in" "$pin")"; then row "$name" dmo "$a" "$(elapsed_of_time_v "$tf")"; else failed_row "$name" dmo; fi
  else
    note "dmo failed on $name (see $OUTDIR/${stem}_dmo.log)"; failed_row "$name" dmo
  fi

  # CGAL
  if [ "$HAVE_CGAL" = 1 ]; then
    for variant in "angle_area|--method angle_area --iters 10 --features $FEATURE_ANGLE --no-flips|cgal angle+area (40°, no flips)" \
                   "tangential_f|--method tangential --iters 10 --features $FEATURE_ANGLE|cgal tangential (40°)" \
                   "tangential|--method tangential --iters 10|cgal tangential (no constraints)"; do
      IFS='|' read -r tag opts label <<< "$variant"
      out="$OUTDIR/${stem}_cgal_${tag}.off"; tf="$OUTDIR/${stem}_cgal_${tag}.time"; log="$OUTDIR/${stem}_cgal_${tag}.log"
      # shellcheck disable=SC2086
      if PEER_TIME_FILE="$tf" "$PEERS/run_cgal.sh" "$pin" "$out" $opts > "$log" 2>&1; then
        grep -q 'WITHOUT Ceres' "$log" && label="$label [no Ceres: angle only]"
        if a="$(assess "$out" "$in" "$pin")"; then row "$name" "$label" "$a" "$(elapsed_of_time_v "$tf")"; else failed_row "$name" "$label"; fi
      else
        note "CGAL ($tag) failed on $name (see $log)"; failed_row "$name" "$label"
      fi
    done
  fi

  # MeshLab Taubin, defaults of run_meshlab.sh (λ 0.5, μ -0.53, 10 steps)
  if [ "$HAVE_MESHLAB" = 1 ]; then
    out="$OUTDIR/${stem}_meshlab_taubin.off"; tf="$OUTDIR/${stem}_meshlab_taubin.time"; log="$OUTDIR/${stem}_meshlab_taubin.log"
    label="meshlab taubin (10 steps)"
    if PEER_TIME_FILE="$tf" "$PEERS/run_meshlab.sh" "$pin" "$out" taubin > "$log" 2>&1; then
      if a="$(assess "$out" "$in" "$pin")"; then row "$name" "$label" "$a" "$(elapsed_of_time_v "$tf")"; else failed_row "$name" "$label"; fi
    else
      note "MeshLab failed on $name (see $log)"; failed_row "$name" "$label"
    fi
  fi
done

echo
echo "dmo: $DMO_BIN ($("$DMO_BIN" --version 2>/dev/null | head -n 1)), threads: ${THREADS:-default}; feature angle $FEATURE_ANGLE°; outputs in $OUTDIR"
echo
echo "| mesh | tool | min q | mean q | H/diag | relV | flipped | corners moved | max feature dev | seconds |"
echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"
awk -F'\t' '{ printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7, $8, $9, $10 }' "$ROWS"
echo
echo "Issue 3 for dmo (corners bit-identical; feature dev <= 1e-3; H <= 2e-3; min q >= every peer within 2e-3):"
echo
echo "| mesh | corners | features | surface | min q vs peers within 2e-3 |"
echo "|---|---|---|---|---|"
$PY - "$ROWS" <<'EOF'
import sys
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1]) if l.strip()]
def num(s):
    try: return float(s.split()[0])
    except (ValueError, IndexError): return None
for mesh in dict.fromkeys(r[0] for r in rows):
    rs = [r for r in rows if r[0] == mesh]
    d = next((r for r in rs if r[1] == "dmo"), None)
    if d is None or d[2] == "failed":
        print("| %s | dmo failed | | | |" % mesh); continue
    c = d[7].split()[0]
    ok_c = c.split("/")[0] == "0"
    fd, H, q = num(d[8]), num(d[4]), num(d[2])
    peers = [(r[1], num(r[2])) for r in rs if r[1] not in ("input", "dmo") and num(r[4]) is not None and num(r[4]) <= 2e-3]
    best = max(peers, key=lambda p: p[1]) if peers else None
    if best is None: qs = "no peer within 2e-3"
    else: qs = "%s: %.4f vs %s %.4f" % ("PASS" if q >= best[1] else "FAIL", q, best[0], best[1])
    print("| %s | %s %s | %s %s | %s %s | %s |" % (mesh,
          "PASS" if ok_c else "FAIL", c,
          "PASS" if fd is not None and fd <= 1e-3 else "FAIL", d[8],
          "PASS" if H is not None and H <= 2e-3 else "FAIL", d[4], qs))
EOF
