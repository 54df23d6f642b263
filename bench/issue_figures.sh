#!/usr/bin/env bash
# Reproduces the figures of the closing notes: dmo with default settings on
# the shared meshes, checked with the independent ../shared/peers/measure.py.
# Usage: bench/issue_figures.sh [DMO_BINARY]   (run from the repository root)
set -euo pipefail
DMO="${1:-build/ci/apps/dmo}"
S=../shared/meshes
M=../shared/peers/measure.py
OUT="$(mktemp -d)"
trap 'rm -rf "$OUT"' EXIT
measure() {  # measure OUT REF -> min, movable min, mean, Hausdorff, volume, inverted
    /usr/bin/python3 "$M" "$1" --ref "$2" --compact --samples 20000 2>/dev/null | tail -1 | /usr/bin/python3 -c '
import json, sys
d = json.loads(sys.stdin.read()); r = d.get("ref", {})
print("min %.4f movable %s mean %.4f H %.2e vol %.5f inverted %s" % (d["quality"]["min"],
      ("%.4f" % d["quality_min_movable"]) if "quality_min_movable" in d else "-", d["quality"]["mean"],
      r.get("hausdorff_rel", 0), r.get("relative_volume", 1), d.get("n_inverted", "-")))'
}
rate() { /usr/bin/python3 -c 'import json,sys; t=json.load(open(sys.argv[1]))["timing"]; print("%d updates in %.3f s: %.0f updates/s" % (t["vertex_updates"], t["seconds"], t["updates_per_second"]))' "$1"; }
echo "== tets, boundary fixed"
for m in cube_tet.msh sphere5k_tet.msh tire.vtk flat-tet-sphere.vtk hand_tet.mesh armadillo13k_tet.msh; do
    "$DMO" optimize "$S/$m" -o "$OUT/f.vtk" --boundary fixed --report "$OUT/f.json" -q
    echo "$m: $(measure "$OUT/f.vtk" "$S/$m"); $(rate "$OUT/f.json")"
done
echo "== tets, boundary slide (default)"
for m in cube_tet.msh sphere5k_tet.msh tire.vtk hand_tet.mesh armadillo13k_tet.msh; do
    "$DMO" optimize "$S/$m" -o "$OUT/s.vtk" --report "$OUT/s.json" -q
    echo "$m: $(measure "$OUT/s.vtk" "$S/$m"); $(rate "$OUT/s.json")"
done
echo "== planar"
for m in transition4to1.off annulus_jittered.off lquad_jittered.off; do
    for b in fixed slide; do
        "$DMO" optimize "$S/$m" -o "$OUT/p.off" --boundary $b --report "$OUT/p.json" -q
        echo "$m $b: $(/usr/bin/python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); print("min %.4f -> %.4f mean %.4f -> %.4f" % (r["before"]["min"], r["after"]["min"], r["before"]["mean"], r["after"]["mean"]))' "$OUT/p.json"); $(rate "$OUT/p.json")"
    done
done
echo "== surfaces (default)"
for m in rocker-arm.off fandisk_aimatshape.off joint.obj input_wheel.off; do
    "$DMO" optimize "$S/$m" -o "$OUT/s.off" --report "$OUT/s.json" -q
    echo "$m: $(measure "$OUT/s.off" "$S/$m"); $(rate "$OUT/s.json")"
done
