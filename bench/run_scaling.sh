#!/usr/bin/env bash
# bench/run_scaling.sh: time per vertex update from 10k to 1M vertices, peak
# memory per tet, and scaling with threads, on the ball-minus-box geometry of
# ../shared/meshes/generated/holed_ball.geo meshed by gmsh at several sizes.
#
# Usage (from the repository root):
#   bench/run_scaling.sh [--dmo PATH] [--out DIR] [--threads "1 2"] [SIZE ...]
#
#   SIZE ...   gmsh CharacteristicLengthMax values (default: 0.068 0.04 0.025 0.0147,
#              about 10k, 50k, 200k and 1M vertices); meshes are cached in DIR
#
# Needs gmsh (Debian's gmsh 4.8) and ../shared/meshes/generated/holed_ball.geo.
# Per mesh and thread count it runs `dmo optimize IN -o OUT --boundary fixed --focus 0
# --iterations 3` (every vertex in every sweep: the kernel) and the default command, and
# prints: vertices, tets, first-sweep µs per update, sweep updates/s, whole command seconds,
# peak memory per tet (report's memory.peak_bytes_per_element).
set -euo pipefail
. "$(dirname "$0")/common.sh"
GEO=../shared/meshes/generated/holed_ball.geo
OUTDIR=out/scaling
THREADS="1 2"
parse_common_args '2,17p' "$@"
SIZES=("${LIST[@]}")
[ ${#SIZES[@]} -gt 0 ] || SIZES=(0.068 0.04 0.025 0.0147)
find_dmo
command -v gmsh >/dev/null || die "gmsh not found (apt-get install -y gmsh)"
[ -f "$GEO" ] || die "$GEO not found"
mkdir -p "$OUTDIR"
echo "| mesh size | vertices | tets | threads | run | µs/update (sweep 1) | sweep updates/s | seconds (command) | min q | peak B/tet |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for h in "${SIZES[@]}"; do
  msh="$OUTDIR/ball_$h.msh"
  if [ ! -f "$msh" ]; then
    sed "s/Mesh.CharacteristicLengthMax = [0-9.]*;/Mesh.CharacteristicLengthMax = $h;/" "$GEO" > "$OUTDIR/ball_$h.geo"
    gmsh -3 "$OUTDIR/ball_$h.geo" -format msh41 -o "$msh" > "$OUTDIR/gmsh_$h.log" 2>&1 || die "gmsh failed for size $h"
  fi
  for t in $THREADS; do
    for run in kernel default; do
      args=(--threads "$t")
      [ "$run" = kernel ] && args+=(--boundary fixed --focus 0 --iterations 3)
      start=$(date +%s.%N)
      "$DMO_BIN" optimize "$msh" -o "$OUTDIR/out.msh" --report "$OUTDIR/r.json" -q "${args[@]}"
      end=$(date +%s.%N)
      /usr/bin/python3 - "$OUTDIR/r.json" "$h" "$t" "$run" "$start" "$end" <<'PY'
import json, sys
r = json.load(open(sys.argv[1])); h, t, run = sys.argv[2:5]; wall = float(sys.argv[6]) - float(sys.argv[5])
s1 = r["history"][0]
print("| %s | %d | %d | %s | %s | %.2f | %.0f | %.2f | %.4f | %.0f |" % (h, sum(r["vertices"].values()),
      r["after"]["count"], t, run, 1e6 * s1["seconds"] / max(1, s1["updates"]), r["timing"]["sweep_updates_per_second"], wall,
      r["after"]["min"], r["memory"]["peak_bytes_per_element"]))
PY
    done
  done
done
