#!/usr/bin/env bash
# bench/run_peers.sh: dmo against Netgen's volume smoother on the shared tet meshes.
#
# Usage (from the repository root):
#   bench/run_peers.sh [--ball] [--slide] [--threads N] [--out DIR] [--dmo PATH] [MESH ...]
#
#   --ball       also mesh ../shared/meshes/generated/holed_ball.geo with gmsh (if gmsh exists)
#   --slide      run dmo with its default boundary handling (sliding) instead of --boundary fixed
#                (Netgen always keeps the boundary)
#   --threads N  dmo --threads (default: dmo's default, all hardware threads)
#   --out DIR    where outputs, reports and logs go (default out/peers)
#   --dmo PATH   the dmo executable (default: $DMO, else the first of build/{release,bench,ci,debug}/apps/dmo)
#   MESH ...     file names under ../shared/meshes (default: the six meshes below)
#
# Needs ../shared/meshes and ../shared/peers (measure.py; run_netgen.sh, which builds
# netgen_opt on first use and needs Debian's netgen-headers, libnglib-dev and libcgal-dev).
# A missing peer or mesh is skipped with a message.
#
# Per mesh it runs
#   dmo optimize IN -o OUT.vtk --boundary fixed --report R.json   (--slide: without --boundary fixed)
#   ../shared/peers/run_netgen.sh IN OUT.node --opt m --steps 10
# measures the input and both outputs with
#   /usr/bin/python3 ../shared/peers/measure.py FILE --no-deviation --compact
# and prints a markdown table. "seconds" is the wall time of the tool's own command:
# the whole dmo CLI (read, optimise, write), and netgen_opt (read .node/.ele, optimise,
# write) without run_netgen.sh's meshio format conversions. "optimizer s" is the time
# the tool reports for the optimisation alone (dmo: timing.optimizer_seconds; Netgen:
# the seconds netgen_opt prints).
set -euo pipefail

. "$(dirname "$0")/common.sh"

OUTDIR=out/peers
BALL=0
SLIDE=0
extra_option() { case "$1" in --ball) BALL=1 ;; --slide) SLIDE=1 ;; *) return 1 ;; esac; }
parse_common_args '2,27p' "$@"
[ ${#LIST[@]} -gt 0 ] || LIST=(cube_tet.msh sphere5k_tet.msh tire.vtk flat-tet-sphere.vtk hand_tet.mesh armadillo13k_tet.msh)

[ -d "$MESHES" ] || die "$MESHES not found (the shared meshes are needed)"
[ -x "$PY" ] || die "$PY not found"
[ -f "$PEERS/measure.py" ] || die "$PEERS/measure.py not found (needed to measure every output)"
[ -x /usr/bin/time ] || die "/usr/bin/time not found (apt-get install -y time)"

find_dmo

HAVE_NETGEN=1
if [ ! -x "$PEERS/run_netgen.sh" ]; then
  note "$PEERS/run_netgen.sh missing: skipping Netgen"; HAVE_NETGEN=0
elif [ ! -f /usr/include/netgen/meshing/meshing.hpp ] || ! ls /usr/lib/x86_64-linux-gnu/netgen/libnglib.so* >/dev/null 2>&1; then
  note "Netgen is not installed (apt-get install -y netgen-headers libnglib-dev libcgal-dev libmpfr-dev): skipping Netgen"
  HAVE_NETGEN=0
fi

mkdir -p "$OUTDIR"
ROWS="$OUTDIR/rows.tsv"
: > "$ROWS"

if [ "$BALL" = 1 ]; then
  if ! command -v gmsh >/dev/null 2>&1; then
    note "gmsh not found: skipping holed_ball (--ball)"
  elif [ ! -f "$MESHES/generated/holed_ball.geo" ]; then
    note "$MESHES/generated/holed_ball.geo not found: skipping holed_ball (--ball)"
  else
    note "meshing holed_ball.geo with gmsh -> /tmp/ball.msh"
    if gmsh -3 "$MESHES/generated/holed_ball.geo" -format msh41 -o /tmp/ball.msh > "$OUTDIR/gmsh_ball.log" 2>&1; then
      LIST+=(/tmp/ball.msh)
    else
      note "gmsh failed on holed_ball.geo (see $OUTDIR/gmsh_ball.log): skipping it"
    fi
  fi
fi

# measure FILE -> prints "min<TAB>movable<TAB>mean<TAB>inverted" from measure.py's last line (JSON)
measure() {
  local json
  local err="$OUTDIR/$(basename "$1").measure.err" json
  json="$($PY "$PEERS/measure.py" "$1" --no-deviation --compact 2> "$err" | tail -n 1)" || return 1
  printf '%s\n' "$json" | $PY -c '
import json, sys
d = json.loads(sys.stdin.read())
q = d["quality"]
mv = d.get("quality_min_movable")
print("\t".join(["%.4f" % q["min"], "-" if mv is None else "%.4f" % mv, "%.4f" % q["mean"], str(d.get("n_inverted", "-"))]))
'
}

# row MESH TOOL MEASUREMENT SECONDS OPT_SECONDS UPDATES_PER_S
row() { printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$1" "$2" "$3" "$4" "$5" "$6" >> "$ROWS"; }

elapsed_of_time_v() {  # seconds from /usr/bin/time -v's "Elapsed (wall clock) time (h:mm:ss or m:ss): ..."
  awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, p, ":"); s = 0; for (i = 1; i <= n; i++) s = s * 60 + p[i]; printf "%.3f", s }' "$1"
}

for m in "${LIST[@]}"; do
  if [ -f "$m" ]; then in="$m"; else in="$MESHES/$m"; fi
  if [ ! -f "$in" ]; then note "mesh $in not found: skipping"; continue; fi
  name="$(basename "$in")"; stem="${name%.*}"
  [ "$in" = /tmp/ball.msh ] && name="holed_ball.geo (gmsh -3)"
  note "== $name"

  if ! meas="$(measure "$in")"; then note "measure.py failed on $in (see $OUTDIR/$name.measure.err)"; continue; fi
  row "$name" input "$meas" - - -

  # dmo
  out="$OUTDIR/${stem}_dmo.vtk"; rep="$OUTDIR/${stem}_dmo.json"; tf="$OUTDIR/${stem}_dmo.time"
  args=(optimize "$in" -o "$out" --report "$rep" -q)
  [ "$SLIDE" = 1 ] || args+=(--boundary fixed)
  [ -n "$THREADS" ] && args+=(--threads "$THREADS")
  if /usr/bin/time -f %e -o "$tf" "$DMO_BIN" "${args[@]}" > "$OUTDIR/${stem}_dmo.log" 2>&1; then
    secs="$(tail -n 1 "$tf")"
    opt=- ups=-
    read -r opt ups < <($PY -c '
import json, sys
t = json.load(open(sys.argv[1]))["timing"]
print("%.3f %.0f" % (t["optimizer_seconds"], t["updates_per_second"]))' "$rep") || note "no timing in $rep"
    if meas="$(measure "$out")"; then row "$name" dmo "$meas" "$secs" "$opt" "$ups"
    else note "measure.py failed on $out"; fi
  else
    note "dmo failed on $name (exit $?, see $OUTDIR/${stem}_dmo.log)"
    row "$name" dmo "failed	-	-	-" - - -
  fi

  # Netgen (OptimizeVolume "m": smoothing only, 10 steps)
  if [ "$HAVE_NETGEN" = 1 ]; then
    out="$OUTDIR/${stem}_netgen.node"; tf="$OUTDIR/${stem}_netgen.time"; log="$OUTDIR/${stem}_netgen.log"
    if PEER_TIME_FILE="$tf" "$PEERS/run_netgen.sh" "$in" "$out" --opt m --steps 10 > "$log" 2>&1; then
      secs="$(elapsed_of_time_v "$tf")"
      opt="$(sed -n 's/^netgen_opt: .*: \([0-9.e+-]*\) s -> .*/\1/p' "$log" | tail -n 1)"
      if meas="$(measure "$out")"; then row "$name" "netgen (m, 10 steps)" "$meas" "$secs" "${opt:--}" -
      else note "measure.py failed on $out"; fi
    else
      note "Netgen failed on $name (see $log)"
      row "$name" "netgen (m, 10 steps)" "failed	-	-	-" - - -
    fi
  fi
done

echo
echo "dmo: $DMO_BIN ($("$DMO_BIN" --version 2>/dev/null | head -n 1)), threads: ${THREADS:-default}; outputs in $OUTDIR"
echo
echo "| mesh | tool | min | movable min | mean | inverted | seconds | optimizer s | dmo vertex updates/s |"
echo "|---|---|---:|---:|---:|---:|---:|---:|---:|"
awk -F'\t' '{ printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7, $8, $9 }' "$ROWS"
