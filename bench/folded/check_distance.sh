#!/usr/bin/env bash
# The distance bound on every mesh given: the default command's report and an
# independent dense two-sided measure (../shared/peers/measure.py) against the
# documented bound (tet boundaries 1e-3, surfaces 5e-4 of the bounding-box diagonal).
# usage: bench/folded/check_distance.sh DMO MESH...
set -u
DMO="$1"; shift
MEASURE="${MEASURE:-$(dirname "$0")/../../../shared/peers/measure.py}"
T="$(mktemp -d)"; trap 'rm -rf "$T"' EXIT
printf '| mesh | bound | report | measure.py | ratio (worst / bound) |\n|---|---:|---:|---:|---:|\n'
for m in "$@"; do
    name=$(basename "$m")
    "$DMO" optimize "$m" -o "$T/out.vtk" --report "$T/r.json" -q 2>/dev/null
    read -r bound report < <(/usr/bin/python3 -c "
import json, sys; r = json.load(open(sys.argv[1]))
b = r['options']['boundary_tolerance_diagonal'] if r['element_type'] == 'tetrahedron' else r['options']['surface_tolerance_diagonal']
print(b, r['geometry']['hausdorff_relative'])" "$T/r.json")
    "$DMO" convert "$m" "$T/in.vtk" 2>/dev/null
    dense=$("$MEASURE" "$T/out.vtk" --ref "$T/in.vtk" --compact 2>/dev/null | /usr/bin/python3 -c "
import json, sys
print(json.loads(sys.stdin.read().strip().splitlines()[-1])['ref']['hausdorff_rel'])")
    /usr/bin/python3 -c "
import sys; b, r, d = map(float, sys.argv[2:5])
print('| %s | %.1e | %.3e | %.3e | %.2f |' % (sys.argv[1], b, r, d, max(r, d) / b))" "$name" "$bound" "$report" "$dense"
done
