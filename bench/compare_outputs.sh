#!/usr/bin/env bash
# bench/compare_outputs.sh REF_DMO NEW_DMO [MESH ...]: runs two dmo executables with the
# same options on every shared mesh (default and --boundary fixed, 2 threads) and
# checks that the outputs are byte-identical; a refactoring must change no result.
# Exits 1 naming the meshes whose outputs differ. Run from the repository root.
set -euo pipefail
[ $# -ge 2 ] || { sed -n 2,5p "$0"; exit 2; }
REF="$1" NEW="$2"
shift 2
MESHES=../shared/meshes
if [ $# -eq 0 ]; then
  set -- $(ls "$MESHES"/*.{off,obj,msh,mesh,vtk,node} 2>/dev/null)
fi
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
differ=0
for mesh in "$@"; do
  name=$(basename "$mesh")
  for mode in slide fixed; do
    for bin in ref new; do
      exe=$REF; [ $bin = new ] && exe=$NEW
      status=0
      "$exe" optimize "$mesh" -o "$WORK/$bin.vtk" --boundary $mode --threads 2 >/dev/null 2>&1 || status=$?
      echo "$status" > "$WORK/$bin.status"
    done
    if cmp -s "$WORK/ref.vtk" "$WORK/new.vtk" && cmp -s "$WORK/ref.status" "$WORK/new.status"; then
      echo "same    $name ($mode, exit $(cat "$WORK/new.status"))"
    else
      echo "DIFFER  $name ($mode)"; differ=1
    fi
    rm -f "$WORK"/*.vtk
  done
done
exit $differ
