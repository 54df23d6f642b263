#!/usr/bin/env bash
# bench/run_busy.sh: dmo on a busy machine. Starts a CPU-bound competitor (one
# `yes > /dev/null` per core it is asked to take), runs dmo optimize on each mesh with
# 1 thread and with 2, idle and busy, best of 3 wall times each, stops the competitor
# after (also on interrupt), and prints a markdown table.
#
# Usage (from the repository root):
#   bench/run_busy.sh [--dmo PATH] [--out DIR] [MESH ...]
#
#   MESH ...   default: tire.vtk (--boundary fixed), house2.node, sphere5k_tet.msh, rocker-arm.off
# A run is `dmo optimize MESH -o OUT.vtu -q` (tire also with --boundary fixed); the
# environment's OMP_WAIT_POLICY is left to dmo (passive unless set).
set -euo pipefail
. "$(dirname "$0")/common.sh"
OUTDIR=out/busy
parse_common_args '2,11p' "$@"
find_dmo
[ ${#LIST[@]} -gt 0 ] || LIST=("$MESHES/tire.vtk" "$MESHES/house2.node" "$MESHES/sphere5k_tet.msh" "$MESHES/rocker-arm.off")
mkdir -p "$OUTDIR"
COMPETITOR=()
stop_competitor() { for pid in "${COMPETITOR[@]+"${COMPETITOR[@]}"}"; do kill "$pid" 2>/dev/null || true; done; COMPETITOR=(); }
trap stop_competitor EXIT INT TERM

best_of_3() {  # prints the best wall time in seconds of three runs of "$@"
  local best=""
  for _ in 1 2 3; do
    local t0 t1
    t0=$(date +%s.%N); "$@" > /dev/null 2>&1 || true; t1=$(date +%s.%N)
    best=$(echo "$t0 $t1 $best" | awk '{ d = $2 - $1; if ($3 == "" || d < $3) print d; else print $3 }')
  done
  printf '%.3f' "$best"
}

declare -A T
for state in idle busy; do
  if [ "$state" = busy ]; then
    yes > /dev/null & COMPETITOR+=($!)
    sleep 0.5
  fi
  for mesh in "${LIST[@]}"; do
    args=(optimize "$mesh" -o "$OUTDIR/out.vtu" -q)
    case "$(basename "$mesh")" in tire.vtk) args+=(--boundary fixed) ;; esac
    for t in 1 2; do T[$state,$mesh,$t]=$(best_of_3 "$DMO_BIN" "${args[@]}" --threads "$t"); done
  done
  stop_competitor
done

echo "| mesh | idle, 1 thread | idle, 2 threads | busy, 1 thread | busy, 2 threads | busy 2 / idle 2 |"
echo "|---|---:|---:|---:|---:|---:|"
for mesh in "${LIST[@]}"; do
  i1=${T[idle,$mesh,1]} i2=${T[idle,$mesh,2]} b1=${T[busy,$mesh,1]} b2=${T[busy,$mesh,2]}
  echo "| $(basename "$mesh") | $i1 | $i2 | $b1 | $b2 | $(echo "$b2 $i2" | awk '{ printf "%.2f", $1 / $2 }') |"
done
echo
echo "busy: one \`yes > /dev/null\` beside dmo; wall seconds, best of 3; $("$DMO_BIN" --version)"
