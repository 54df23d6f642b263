#!/usr/bin/env bash
# bench/run_unseen.sh: the issue's throughput figure on tet meshes nothing was
# tuned on: gmsh meshes of the small geometries in bench/geo (a torus, a
# cylinder with a box cavity, a ball with a spherical cavity), default command,
# best of N runs: timing.vertex_updates / timing.seconds.
#
# Usage (from the repository root):
#   bench/run_unseen.sh [--dmo PATH] [--threads N] [--out DIR] [--runs N] [GEO ...]
#
#   GEO ...    .geo files (default: bench/geo/*.geo); meshes are cached in DIR
#   --runs N   runs per mesh; the fastest is reported (default 3)
#
# Needs gmsh (Debian's gmsh 4.8; an external program, not linked). Prints a
# markdown table: vertices, tets, vertex roles, updates, seconds, updates/s,
# sweep updates/s, min quality before and after, H/diag.
set -euo pipefail

. "$(dirname "$0")/common.sh"

OUTDIR=out/unseen
split_runs_option "$@"
parse_common_args '2,16p' ${ARGS[@]+"${ARGS[@]}"}
[ ${#LIST[@]} -gt 0 ] || LIST=(bench/geo/*.geo)
command -v gmsh >/dev/null || die "gmsh not found (apt-get install -y gmsh)"
[ -x "$PY" ] || PY=python3
find_dmo
mkdir -p "$OUTDIR"

echo "dmo: $DMO_BIN ($("$DMO_BIN" --version)), threads: ${THREADS:-default}, best of $RUNS runs; meshes and outputs in $OUTDIR"
echo
echo "| geometry | vertices | tets | interior / surface / feature | updates | seconds | updates/s | sweep updates/s | min before -> after | H/diag |"
echo "|---|---:|---:|---|---:|---:|---:|---:|---|---:|"
for geo in "${LIST[@]}"; do
  [ -f "$geo" ] || { note "$geo not found: skipped"; continue; }
  name=$(basename "${geo%.geo}")
  mesh="$OUTDIR/$name.msh"
  if [ ! -f "$mesh" ]; then
    gmsh -3 "$geo" -format msh41 -o "$mesh" > "$OUTDIR/$name.gmsh.log" 2>&1 || { note "gmsh failed on $geo"; continue; }
  fi
  for i in $(seq 1 "$RUNS"); do
    "$DMO_BIN" optimize "$mesh" -o "$OUTDIR/$name.out.vtk" --report "$OUTDIR/$name.$i.json" -q ${THREADS:+--threads "$THREADS"} ||
      { note "dmo failed on $mesh"; continue 2; }
  done
  "$PY" - "$name" "$OUTDIR/$name" "$RUNS" <<'PY'
import json, sys
name, base, runs = sys.argv[1], sys.argv[2], int(sys.argv[3])
rs = [json.load(open(f"{base}.{i}.json")) for i in range(1, runs + 1)]
r = min(rs, key=lambda r: r["timing"]["seconds"])
t, v = r["timing"], r["vertices"]
print(f"| {name} | {sum(v.values())} | {r['before']['count']} | {v['interior']} / {v['surface']} / {v['feature']} | "
      f"{t['vertex_updates']} | {t['seconds']:.3f} | **{t['updates_per_second'] / 1e3:.0f}k** | "
      f"{t['sweep_updates_per_second'] / 1e3:.0f}k | {r['before']['min']:.3f} -> {r['after']['min']:.3f} | "
      f"{r['geometry']['hausdorff_relative']:.2e} |")
PY
done
