#!/usr/bin/env bash
# Time per vertex update of every metric on the same mesh (tets, fixed
# boundary: interior updates only), side by side for one or two binaries, and
# whether their outputs are identical.
# usage: bench/run_metrics.sh [--before DMO_OLD] DMO [MESH]
set -eu
before=""
if [ "${1:-}" = "--before" ]; then before="$2"; shift 2; fi
DMO="$1"
MESH="${2:-$(dirname "$0")/../data/cube_tet.msh}"
T="$(mktemp -d)"; trap 'rm -rf "$T"' EXIT
us() { /usr/bin/python3 -c "import json,sys; r=json.load(open(sys.argv[1])); t=r['timing']; print('%.2f %d %.4f' % (1e6*sum(h['seconds'] for h in r['history'])/max(1,t['vertex_updates']), t['vertex_updates'], r['after']['min']))" "$1"; }
printf '| metric | µs/update%s | updates | min after | vs mean_ratio |\n|---|---:|---:|---:|---:|\n' "${before:+ before → after}"
base=""
for metric in mean_ratio min_angle radius_ratio condition scaled_jacobian; do
    "$DMO" optimize "$MESH" -o "$T/a.vtk" --metric "$metric" --boundary fixed --threads 2 -q --report "$T/a.json"
    read -r t n q < <(us "$T/a.json")
    [ -z "$base" ] && base="$t"
    col="$t"
    if [ -n "$before" ]; then
        "$before" optimize "$MESH" -o "$T/b.vtk" --metric "$metric" --boundary fixed --threads 2 -q --report "$T/b.json"
        read -r tb nb qb < <(us "$T/b.json")
        same=$(cmp -s "$T/a.vtk" "$T/b.vtk" && echo "identical" || echo "differs")
        col="$tb → $t ($same)"
    fi
    printf '| %s | %s | %s | %s | %.1fx |\n' "$metric" "$col" "$n" "$q" "$(/usr/bin/python3 -c "print($t/$base)")"
done
