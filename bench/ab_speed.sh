#!/usr/bin/env bash
# bench/ab_speed.sh A_DMO B_DMO [MESH ...]: the default command's throughput
# (vertex updates per second of the whole optimisation, from the report) of two
# dmo executables, runs interleaved A, B, A, B... (5 each), best run of each;
# prints the ratio B/A per mesh. Run from the repository root.
set -euo pipefail
[ $# -ge 2 ] || { sed -n 2,5p "$0"; exit 2; }
A="$1" B="$2"
shift 2
[ $# -gt 0 ] || set -- sphere5k_tet.msh bunny_tet_jigsaw.msh armadillo.obj annulus_jittered.off
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
rate() {  # executable mesh -> updates/s
  "$1" optimize "../shared/meshes/$2" -o "$WORK/out.vtk" --quiet --report "$WORK/r.json" >/dev/null 2>&1 || true
  /usr/bin/python3 -c "import json; t=json.load(open('$WORK/r.json'))['timing']; print(t['vertex_updates']/t['seconds'])"
}
printf "%-24s %12s %12s %6s\n" mesh A_upd/s B_upd/s B/A
for mesh in "$@"; do
  best_a=0 best_b=0
  for _ in 1 2 3 4 5; do
    a=$(rate "$A" "$mesh"); b=$(rate "$B" "$mesh")
    best_a=$(/usr/bin/python3 -c "print(max($best_a, $a))"); best_b=$(/usr/bin/python3 -c "print(max($best_b, $b))")
  done
  /usr/bin/python3 -c "print('%-24s %12.0f %12.0f %6.2f' % ('$mesh', $best_a, $best_b, $best_b / $best_a))"
done
