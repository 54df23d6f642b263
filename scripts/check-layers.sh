#!/usr/bin/env bash
# scripts/check-layers.sh: every source layer includes only itself and the
# layers below it (public headers count as the layer that implements them).
# The layers, bottom up, and what each may include:
#   parallel  -                      thread counts, vertex chunks
#   mesh      parallel               mesh model, topology, orientation, order
#   metrics   mesh parallel          element metrics, quality statistics
#   geometry  mesh                   given analytic surfaces
#   io        mesh                   file formats
#   surface   geometry metrics mesh parallel   estimated surface, features, distances
#   optimizer surface geometry metrics mesh parallel   DMO
# Exits 1 listing each include that reaches upwards. Run from anywhere.
set -euo pipefail
cd "$(dirname "$0")/.."
declare -A allowed=(
  [parallel]="parallel"
  [mesh]="mesh parallel"
  [metrics]="metrics mesh parallel"
  [geometry]="geometry mesh"
  [io]="io mesh"
  [surface]="surface geometry metrics mesh parallel"
  [optimizer]="optimizer surface geometry metrics mesh parallel"
)
# The layer of each public header.
declare -A public=(
  [mesh.hpp]=mesh [error.hpp]=mesh [metrics.hpp]=metrics [quality.hpp]=metrics
  [given_surface.hpp]=geometry [geometry_change.hpp]=surface [io.hpp]=io
  [optimize.hpp]=optimizer [options.hpp]=optimizer [option_fields.hpp]=optimizer
)
bad=0
check() {  # file layer
  local file=$1 layer=$2 target dep
  while IFS= read -r target; do
    case "$target" in
      dmo/*) dep=${public[${target#dmo/}]:-}
             [ -n "$dep" ] || { echo "$file: includes $target, a public header of no layer"; bad=1; continue; } ;;
      *) dep=${target%%/*} ;;
    esac
    [ -n "${allowed[$dep]:-}" ] || { echo "$file: includes $target of no known layer"; bad=1; continue; }
    case " ${allowed[$layer]} " in *" $dep "*) ;; *) echo "$file ($layer) includes $target ($dep): upwards"; bad=1 ;; esac
  done < <(sed -n 's/^#include "\([^"]*\)".*/\1/p' "$file")
}
for dir in src/*/; do
  layer=$(basename "$dir")
  [ -n "${allowed[$layer]:-}" ] || { echo "$dir: a layer not listed in $0"; bad=1; continue; }
  for f in "$dir"*.[ch]pp; do check "$f" "$layer"; done
done
for f in include/dmo/*.hpp; do
  layer=${public[$(basename "$f")]:-}
  [ -n "$layer" ] || { echo "$f: a public header of no layer (list it in $0)"; bad=1; continue; }
  check "$f" "$layer"
done
[ $bad = 0 ] && echo "layers: every include goes downwards"
exit $bad
