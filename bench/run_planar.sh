#!/usr/bin/env bash
# bench/run_planar.sh: dmo on the planar shared meshes, with sliding and with fixed boundary.
#
# Usage (from the repository root):
#   bench/run_planar.sh [--threads N] [--out DIR] [--dmo PATH] [MESH ...]
#
#   --threads N  dmo --threads (default: dmo's default, all hardware threads)
#   --out DIR    where outputs and reports go (default out/planar)
#   --dmo PATH   the dmo executable (default: $DMO, else the first of build/{release,bench,ci,debug}/apps/dmo)
#   MESH ...     file names under ../shared/meshes, else under data/
#                (default: transition4to1.off annulus_jittered.off lquad_jittered.off)
#
# Per mesh it runs
#   dmo optimize IN -o OUT.vtk --report R.json                    (boundary: slide, the planar default)
#   dmo optimize IN -o OUT.vtk --boundary fixed --report R.json
# and prints a markdown table of the report's before/after min and mean (mean ratio),
# sweeps, stop reason, optimiser seconds and vertex updates per second.
set -euo pipefail

. "$(dirname "$0")/common.sh"

OUTDIR=out/planar
parse_common_args '2,18p' "$@"
[ ${#LIST[@]} -gt 0 ] || LIST=(transition4to1.off annulus_jittered.off lquad_jittered.off)
[ -x "$PY" ] || die "$PY not found"

find_dmo

mkdir -p "$OUTDIR"
ROWS="$OUTDIR/rows.md"
: > "$ROWS"

for m in "${LIST[@]}"; do
  in=""
  for c in "$m" "../shared/meshes/$m" "data/$m"; do
    if [ -f "$c" ]; then in="$c"; break; fi
  done
  if [ -z "$in" ]; then note "mesh $m not found (looked in ../shared/meshes and data/): skipping"; continue; fi
  name="$(basename "$in")"; stem="${name%.*}"
  for mode in slide fixed; do
    out="$OUTDIR/${stem}_${mode}.vtk"; rep="$OUTDIR/${stem}_${mode}.json"; log="$OUTDIR/${stem}_${mode}.log"
    args=(optimize "$in" -o "$out" --report "$rep" -q)
    [ "$mode" = fixed ] && args+=(--boundary fixed)
    [ -n "$THREADS" ] && args+=(--threads "$THREADS")
    note "$name, boundary $mode"
    if "$DMO_BIN" "${args[@]}" > "$log" 2>&1; then
      $PY -c '
import json, sys
r = json.load(open(sys.argv[1]))
b, a, t = r["before"], r["after"], r["timing"]
print("| %s | %s | %d | %.4f | %.4f | %.4f | %.4f | %d -> %d | %d | %s | %.3f | %.0f |" % (
    sys.argv[2], sys.argv[3], b["count"], b["min"], a["min"], b["mean"], a["mean"], b["inverted"], a["inverted"],
    r["iterations"], r["stop_reason"].split(":")[0], t["optimizer_seconds"], t["updates_per_second"]))
' "$rep" "$name" "$mode" >> "$ROWS" || { note "could not read $rep"; echo "| $name | $mode | report unreadable |||||||||" >> "$ROWS"; }
    else
      rc=$?
      note "dmo failed on $name with boundary $mode (exit $rc, see $log)"
      echo "| $name | $mode | failed (exit $rc) |||||||||" >> "$ROWS"
    fi
  done
done

echo
echo "dmo: $DMO_BIN ($("$DMO_BIN" --version 2>/dev/null | head -n 1)), threads: ${THREADS:-default}; outputs in $OUTDIR"
echo
echo "| mesh | boundary | elements | min before | min after | mean before | mean after | inverted | sweeps | stop | optimizer s | vertex updates/s |"
echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|"
cat "$ROWS"
