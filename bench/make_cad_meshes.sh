#!/usr/bin/env bash
# bench/make_cad_meshes.sh: the CAD part meshes that bench/run_cad.sh optimises and checks.
#
# Usage (from the repository root):
#   bench/make_cad_meshes.sh [--out DIR] [NAME ...]
#
#   --out DIR  where the meshes go (default out/cad)
#   NAME ...   some of: box_holes bracket three_materials two_materials_plane (default: all)
#
# gmsh (an external program: apt-get install gmsh python3-gmsh python3-meshio python3-numpy
# python3-scipy) meshes bench/geo/cad/NAME.geo (OpenCASCADE) with one thread into, per NAME:
#   NAME.msh             MSH 4.1 as Gmsh writes it: the elements of the physical groups (the
#                        volumes and the outer faces; never the material interfaces)
#   NAME_rough.msh       the same meshed with Mesh.Optimize = 0: Gmsh's own tet optimisation
#                        left out, so slivers remain (min mean ratio about 0.01-0.03)
#   *.model.msh          each of them with every element (Mesh.SaveAll: points, curve lines,
#                        all triangles), the same nodes: the model that check_cad.py reads
#   *_frozen.msh         multi-material meshes only: the copy with a point element on every
#                        interface vertex (bench/cad/freeze_interface.py), which dmo holds fixed
# Reruns give byte-identical files. Then bench/cad/check_cad.py compares each mesh with itself
# (every figure must be zero) and a table lists the meshes: vertices, tets, planar faces,
# curves, model points, interface vertices, mean ratio.
set -euo pipefail

. "$(dirname "$0")/common.sh"

OUTDIR=out/cad
parse_common_args '2,22p' "$@"
ALL=(box_holes bracket three_materials two_materials_plane)
[ ${#LIST[@]} -gt 0 ] || LIST=("${ALL[@]}")
command -v gmsh >/dev/null || die "gmsh not found (apt-get install -y gmsh python3-gmsh python3-meshio python3-numpy python3-scipy)"
$PY -c 'import gmsh, meshio, numpy, scipy' 2>/dev/null || die "$PY lacks gmsh/meshio/numpy/scipy (apt-get install -y python3-gmsh python3-meshio python3-numpy python3-scipy)"
mkdir -p "$OUTDIR"

# mesh GEO OUT [gmsh options]: one Gmsh run, its log beside the mesh
mesh() {
  local geo="$1" out="$2"
  shift 2
  gmsh -3 -nt 1 -format msh41 "$@" "$geo" -o "$out" > "${out%.msh}.log" 2>&1 ||
    die "gmsh failed on $geo (see ${out%.msh}.log)"
}

ROWS="$OUTDIR/meshes.md"
: > "$ROWS"
for name in "${LIST[@]}"; do
  geo=bench/geo/cad/$name.geo
  [ -f "$geo" ] || { note "unknown mesh $name (known: ${ALL[*]}): skipped"; continue; }
  for base in "$name" "${name}_rough"; do
    opts=()
    [ "$base" = "$name" ] || opts=(-setnumber Mesh.Optimize 0)
    mesh "$geo" "$OUTDIR/$base.msh" "${opts[@]}"
    mesh "$geo" "$OUTDIR/$base.model.msh" "${opts[@]}" -setnumber Mesh.SaveAll 1
    if [ "$(grep -c '^3 [0-9]* "' "$OUTDIR/$base.msh")" -gt 1 ]; then
      $PY bench/cad/freeze_interface.py "$OUTDIR/$base.model.msh" "$OUTDIR/${base}_frozen.msh" > /dev/null ||
        die "freeze_interface.py failed on $base"
    fi
    $PY bench/cad/check_cad.py "$OUTDIR/$base.msh" "$OUTDIR/$base.msh" --geo "$geo" --hausdorff 1e-12 --json \
      > "$OUTDIR/$base.self.txt" || die "check_cad.py failed on $base"
    $PY -c '
import json, sys
r = json.loads(open(sys.argv[1]).read().splitlines()[-1])
p, c, it, q = r["planes"], r["curves"], r["interface"], r["quality"]
zero = (r["moved_vertices"] == 0 and p["off"] == 0 and c["off"] == 0 and r["points"]["moved"] == 0 and
        r["boundary"]["within"] and (it is None or it["moved"] == 0 and it["hausdorff"] <= 1e-12))
seams = sum(x["seam"] for x in c["per_curve"])
flat = max([f["input_flatness"] for f in p["per_face"]] or [0])
print("| %s | %d | %d | %d of %d (flat to %.0e) | %d (%d seams) | %d | %s | %.3f | %.3f | %s |" % (
    sys.argv[2], r["vertices"], r["tets"], p["faces"], p["of_faces"], flat, c["curves"], seams,
    r["points"]["points"], "-" if it is None else it["vertices"], q["min_before"], q["mean_before"],
    "yes" if zero else "NO"))
' "$OUTDIR/$base.self.txt" "$base" >> "$ROWS"
  done
done

echo
echo "meshes in $OUTDIR (gmsh $(gmsh --version 2>&1))"
echo
echo "| mesh | vertices | tets | planar faces | curves | model points | interface vertices | min mean ratio | mean | self-check zero |"
echo "|---|---:|---:|---|---|---:|---:|---:|---:|---|"
cat "$ROWS"
