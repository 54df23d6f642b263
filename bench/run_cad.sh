#!/usr/bin/env bash
# bench/run_cad.sh: is dmo faithful to the CAD model of a Gmsh part? dmo on the meshes of
# bench/make_cad_meshes.sh, each output checked by bench/cad/check_cad.py.
#
# Usage (from the repository root):
#   bench/run_cad.sh [--out DIR] [--dmo PATH] [--threads N] [NAME ...] [-- DMO_ARGS ...]
#
#   --out DIR    the meshes (made there when missing) and, under DIR/runs, outputs, reports
#                and check_cad.py's JSON (default out/cad)
#   --dmo PATH   the dmo executable (default: $DMO, else the first of build/{release,bench,ci,debug}/apps/dmo)
#   --threads N  dmo --threads (default: dmo's default)
#   NAME ...     some of: box_holes bracket three_materials two_materials_plane (default: all);
#                each is run as NAME (Gmsh's output) and NAME_rough (without Gmsh's optimisation)
#   DMO_ARGS     after --: one more run per mesh with these options (e.g. -- --no-boundary-offset)
#
# Runs per mesh, each `dmo optimize IN -o OUT.msh --report R.json` plus:
#   default             nothing (boundary slide)
#   --boundary fixed    every boundary vertex kept
#   DMO_ARGS            when given
#   interface frozen    multi-material meshes: the default command on NAME_frozen.msh, whose
#                       interface vertices carry point elements (dmo holds those fixed)
# The table has check_cad.py's columns (see its --help): the boundary's Hausdorff bound is the
# run's boundary_tolerance_diagonal from dmo's report. Below it, per mesh, what the default run
# meets: planar faces, curves and model points exact (1e-12 of the diagonal), interface moved
# and staying on the input interface (1e-12), the minimum above the interface-frozen run's,
# the boundary within the bound. Needs what make_cad_meshes.sh needs; about two minutes.
set -euo pipefail

. "$(dirname "$0")/common.sh"

OUTDIR=out/cad
COMMON=()
DMO_ARGS=()
while [ $# -gt 0 ]; do
  if [ "$1" = "--" ]; then shift; DMO_ARGS=("$@"); break; fi
  COMMON+=("$1"); shift
done
parse_common_args '2,30p' "${COMMON[@]+"${COMMON[@]}"}"
ALL=(box_holes bracket three_materials two_materials_plane)
[ ${#LIST[@]} -gt 0 ] || LIST=("${ALL[@]}")
for name in "${LIST[@]}"; do
  [ -f "bench/geo/cad/$name.geo" ] || die "unknown mesh $name (known: ${ALL[*]})"
done
find_dmo

missing=()
for name in "${LIST[@]}"; do
  [ -f "$OUTDIR/${name}_rough.model.msh" ] && [ -f "$OUTDIR/$name.model.msh" ] || missing+=("$name")
done
if [ ${#missing[@]} -gt 0 ]; then
  note "making ${missing[*]} in $OUTDIR"
  bench/make_cad_meshes.sh --out "$OUTDIR" "${missing[@]}" > /dev/null
fi

RUNS="$OUTDIR/runs"
mkdir -p "$RUNS"
ROWS="$RUNS/rows.md"
JSON="$RUNS/checks.jsonl"
: > "$ROWS"
: > "$JSON"

# run BASE LABEL SLUG INPUT [dmo options]: one dmo run and its check, a row into ROWS
run() {
  local base="$1" label="$2" slug="$3" in="$4"
  shift 4
  local out="$RUNS/$base.$slug.msh" rep="$RUNS/$base.$slug.json" log="$RUNS/$base.$slug.log"
  local args=(optimize "$in" -o "$out" --report "$rep" -q "$@")
  [ -n "$THREADS" ] && args+=(--threads "$THREADS")
  note "$base: $label"
  local rc=0
  "$DMO_BIN" "${args[@]}" > "$log" 2>&1 || rc=$?
  if [ $rc -ne 0 ]; then
    echo "| $base | $label | dmo failed (exit $rc, see $log) |||||||||||||" >> "$ROWS"
    return
  fi
  local bound
  bound=$($PY -c 'import json, sys; print(json.load(open(sys.argv[1]))["options"]["boundary_tolerance_diagonal"])' "$rep")
  if $PY bench/cad/check_cad.py "$in" "$out" --model "$OUTDIR/$base.model.msh" --geo "bench/geo/cad/${base%_rough}.geo" \
      --hausdorff "$bound" --name "$base" --run="$label" --json > "$RUNS/$base.$slug.check" 2>> "$log"; then
    head -n 1 "$RUNS/$base.$slug.check" >> "$ROWS"
    tail -n 1 "$RUNS/$base.$slug.check" >> "$JSON"
  else
    echo "| $base | $label | check_cad.py failed (see $log) |||||||||||||" >> "$ROWS"
  fi
}

for name in "${LIST[@]}"; do
  for base in "$name" "${name}_rough"; do
    in="$OUTDIR/$base.msh"
    run "$base" default default "$in"
    run "$base" "--boundary fixed" fixed "$in" --boundary fixed
    [ ${#DMO_ARGS[@]} -eq 0 ] || run "$base" "${DMO_ARGS[*]}" given "$in" "${DMO_ARGS[@]}"
    [ ! -f "$OUTDIR/${base}_frozen.msh" ] || run "$base" "interface frozen" frozen "$OUTDIR/${base}_frozen.msh"
  done
done

echo
echo "dmo: $DMO_BIN ($("$DMO_BIN" --version 2>/dev/null | head -n 1)), threads: ${THREADS:-default}; outputs in $RUNS"
echo "distances relative to the bounding-box diagonal; 'off' counts vertices farther than 1e-12"
echo
$PY -c 'import os, sys; sys.path.insert(0, "bench/cad"); from check_cad import HEADER; print(HEADER)'
cat "$ROWS"
echo
$PY bench/cad/verdicts.py "$JSON"
