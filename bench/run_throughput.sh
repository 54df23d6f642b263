#!/usr/bin/env bash
# bench/run_throughput.sh: the report's throughput of the default command on
# the shared meshes: timing.vertex_updates / timing.seconds (set-up included)
# and the sweeps alone, best of N runs each, with the set-up by phase.
#
# Usage (from the repository root):
#   bench/run_throughput.sh [--dmo PATH] [--threads N] [--out DIR] [--runs N] [MESH ...]
#
#   MESH ...   file names in ../shared/meshes (default: every tet, surface and
#              planar mesh the issues name, plus some not tuned on)
#   --runs N   runs per mesh and mode; the fastest is reported (default 3)
#
# Per tet mesh it runs the default command and `--boundary fixed`; per
# surface or planar mesh the default command. Prints a markdown table:
# updates, seconds, set-up seconds, updates/s (the issue's figure), sweep
# updates/s, the three largest set-up phases, min quality, H/diag.
set -euo pipefail

. "$(dirname "$0")/common.sh"

OUTDIR=out/throughput
split_runs_option "$@"
parse_common_args '2,18p' ${ARGS[@]+"${ARGS[@]}"}
TETS=(cube_tet.msh sphere5k_tet.msh flat-tet-sphere.vtk tire.vtk hand_tet.mesh armadillo13k_tet.msh
      box3d_tet_jigsaw.msh bunny_tet_jigsaw.msh house2.node bunny_tet.mesh screw_tet.msh)
OTHERS=(rocker-arm.off fandisk_aimatshape.off joint.obj input_wheel.off fandisk_jigsaw.msh elephant.obj
        fertility.off stanford-bunny.off armadillo.obj camelhead.off face.obj hemisphere.off
        max-planck-decimated.obj wheel_jigsaw.msh piece_jigsaw.msh
        annulus_jittered.off transition4to1.off lquad_jittered.off)
[ ${#LIST[@]} -gt 0 ] || LIST=("${TETS[@]}" "${OTHERS[@]}")
[ -x "$PY" ] || PY=python3
find_dmo
mkdir -p "$OUTDIR"

is_tet() { for t in "${TETS[@]}"; do [ "$t" = "$1" ] && return 0; done; return 1; }

run() {  # mesh label args...
  local m="$1" label="$2"
  shift 2
  local base="$OUTDIR/${m%.*}_$label"
  for i in $(seq 1 "$RUNS"); do
    "$DMO_BIN" optimize "$MESHES/$m" -o "$base.vtk" --report "$base.$i.json" -q ${THREADS:+--threads "$THREADS"} "$@" ||
      { note "dmo failed on $m ($label)"; return 0; }
  done
  "$PY" - "$m" "$label" "$base" "$RUNS" <<'PY'
import json, sys
m, label, base, runs = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
rs = [json.load(open(f"{base}.{i}.json")) for i in range(1, runs + 1)]
r = min(rs, key=lambda r: r["timing"]["seconds"])
t, p = r["timing"], r["setup_phases"]
top = sorted(p["order"], key=lambda k: -p["seconds"][k])[:3]
phases = ", ".join(f"{k} {1e3 * p['seconds'][k]:.1f}" for k in top)
print(f"| {m} | {label} | {t['vertex_updates']} | {t['seconds']:.3f} | {t['setup_seconds']:.3f} | "
      f"**{t['updates_per_second'] / 1e3:.0f}k** | {t['sweep_updates_per_second'] / 1e3:.0f}k | {phases} | "
      f"{r['after']['min']:.4f} | {r['geometry']['hausdorff_relative']:.2e} |")
PY
}

echo "dmo: $DMO_BIN ($("$DMO_BIN" --version)), threads: ${THREADS:-default}, best of $RUNS runs; outputs in $OUTDIR"
echo
echo "| mesh | run | updates | seconds | set-up s | updates/s | sweep updates/s | largest set-up phases (ms) | min | H/diag |"
echo "|---|---|---:|---:|---:|---:|---:|---|---:|---:|"
for m in "${LIST[@]}"; do
  [ -f "$MESHES/$m" ] || { note "$MESHES/$m not found: skipped"; continue; }
  run "$m" default
  if is_tet "$m"; then run "$m" fixed --boundary fixed; fi
done
