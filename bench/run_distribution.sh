#!/usr/bin/env bash
# bench/run_distribution.sh: the whole quality distribution (min, p1, p5, mean of the mean
# ratio), not only the minimum: the input, dmo --polish 0 (max-min sweeps only), dmo's
# default (the polish sweeps after them) and Netgen's smoother, each output measured by
# ../shared/peers/measure.py.
#
# Usage (from the repository root):
#   bench/run_distribution.sh [--out DIR] [--dmo PATH] [--threads N] [--balls "H ..."] [--repeat N] [MESH ...]
#
#   --out DIR     outputs, reports, logs and the cached gmsh meshes (default out/distribution)
#   --dmo PATH    the dmo executable (default: $DMO, else the first of build/{release,bench,ci,debug}/apps/dmo)
#   --threads N   dmo --threads (default 1: like Netgen, and on a busy machine the time of
#                 small multi-threaded runs is mostly waiting for the other threads' turn)
#   --balls "H .." gmsh CharacteristicLengthMax values for ../shared/meshes/generated/holed_ball.geo
#                 (default "0.087 0.039": about 30k and 300k tets; "" = none)
#   --repeat N    run every dmo and Netgen command N times and show the best time (default 2);
#                 dmo's repeats must write byte-identical outputs (checked)
#   MESH ...      meshes to run instead of the default set: paths, or names under ../shared/meshes
#                 (the gmsh balls come too unless --balls "")
#
# Default set: every mesh of ../shared/meshes (tet meshes: .msh, .mesh, .vtk, house2.node;
# dmo quality tells tets from triangles and quads), plus ../shared/peers/testmeshes/
# cube_perturbed.msh and sphere.msh, plus holed_ball.geo meshed by gmsh -3 at the --balls sizes.
#
# Runs per mesh:
#   tet meshes of ../shared/meshes and MESH arguments with tets: boundary fixed and slide (dmo's default)
#   testmeshes and the gmsh balls: boundary fixed only
#   triangle and quad meshes (surfaces, planar): dmo's default boundary (slide), no Netgen
#   dmo in two variants: `dmo optimize IN -o OUT.vtk --polish 0 --report R.json` and the same without --polish
#   Netgen: ../shared/peers/run_netgen.sh IN OUT.node --opt m --steps 10 (OptimizeVolume smoothing only;
#           Netgen keeps every boundary vertex fixed, it has no sliding)
#
# Every input and output (of the first of the repeats) is measured by `measure.py FILES
# --no-deviation --compact`, run as a program; p5 comes from measure.py's own readers and
# quality functions (its JSON has no p5).
# The figures are checked against dmo's report (before/after min, mean and the nearest-rank
# p1 and p5; see bench/distribution/tabulate.py). Seconds: dmo's report timing.seconds; Netgen:
# /usr/bin/time's wall time of netgen_opt alone (run_netgen.sh's format conversions left out).
# JIGSAW .msh files, which meshio cannot read, are written as .vtk by `dmo convert` first, and
# measure.py and Netgen get that copy.
#
# Needs /usr/bin/python3 with python3-numpy, python3-meshio, python3-scipy; gmsh for the balls;
# Netgen (apt-get install -y netgen-headers libnglib-dev libcgal-dev libmpfr-dev: run_netgen.sh
# builds netgen_opt on first use). A missing peer or mesh is skipped with a message.
# The balls are meshed once into DIR (`gmsh -3 -clmax` loses to the .geo's own size, so a
# two-line .geo includes holed_ball.geo and sets Mesh.CharacteristicLengthMax after it).
# About 5 minutes on 2 busy cores.
set -euo pipefail

. "$(dirname "$0")/common.sh"

OUTDIR=out/distribution
THREADS=1
BALLS="0.087 0.039"
REPEAT=2
# --balls takes a value: split it off before the common parser sees the words.
args=()
while [ $# -gt 0 ]; do
  if [ "$1" = --balls ]; then [ $# -ge 2 ] || die "--balls needs a value"; BALLS="$2"; shift 2; continue; fi
  if [ "$1" = --repeat ]; then [ $# -ge 2 ] || die "--repeat needs a value"; REPEAT="$2"; shift 2; continue; fi
  args+=("$1"); shift
done
parse_common_args '2,47p' ${args[@]+"${args[@]}"}

[[ "$REPEAT" =~ ^[1-9][0-9]*$ ]] || die "--repeat needs a positive whole number, not '$REPEAT'"
[ -d "$MESHES" ] || die "$MESHES not found (the shared meshes are needed)"
[ -x "$PY" ] || die "$PY not found"
[ -x "$PEERS/measure.py" ] || die "$PEERS/measure.py not found (needed to measure every output)"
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
RUNS="$OUTDIR/runs.tsv"
: > "$RUNS"
START=$SECONDS

# The cases: "path<TAB>label<TAB>modes" (modes: "fixed slide", "fixed" or "surface");
# the triangle and quad meshes go last.
CASES=()
CASES_2D=()
# kind_of FILE: tet, 2d, or nothing when dmo cannot read it (from `dmo quality`'s first line)
kind_of() {
  local out line
  out="$("$DMO_BIN" quality "$1" 2>/dev/null)" || return 0
  line="${out%%$'\n'*}"
  case "$line" in
    *tetrahedron*) echo tet ;;
    *triangle*|*quad*) echo 2d ;;
  esac
}
add_case() {  # add_case PATH LABEL [fixed-only]
  local k; k="$(kind_of "$1")"
  case "$k" in
    tet) if [ "${3:-}" = fixed-only ]; then CASES+=("$1	$2	fixed"); else CASES+=("$1	$2	fixed slide"); fi ;;
    2d) CASES_2D+=("$1	$2	surface") ;;
    *) note "$1: dmo quality cannot read it or it has neither tets nor triangles/quads: skipping" ;;
  esac
}

if [ ${#LIST[@]} -gt 0 ]; then
  for m in "${LIST[@]}"; do
    if [ -f "$m" ]; then add_case "$m" "$(basename "$m")"
    elif [ -f "$MESHES/$m" ]; then add_case "$MESHES/$m" "$m"
    else note "mesh $m not found: skipping"; fi
  done
else
  for f in "$MESHES"/*; do
    case "$f" in
      *.msh|*.mesh|*.vtk|*.vtu|*.node|*.off|*.obj|*.ply|*.stl) add_case "$f" "$(basename "$f")" ;;
    esac
  done
  for t in cube_perturbed.msh sphere.msh; do
    if [ -f "$PEERS/testmeshes/$t" ]; then add_case "$PEERS/testmeshes/$t" "peers/testmeshes/$t" fixed-only
    else note "$PEERS/testmeshes/$t not found: skipping"; fi
  done
fi

# The gmsh balls. `gmsh -3 -clmax H` does not win over the .geo's own
# Mesh.CharacteristicLengthMax, so a two-line .geo includes it and sets the size after it.
GEO="$MESHES/generated/holed_ball.geo"
if [ -n "$BALLS" ]; then
  if ! command -v gmsh >/dev/null 2>&1; then note "gmsh not found (apt-get install -y gmsh): skipping the balls"
  elif [ ! -f "$GEO" ]; then note "$GEO not found: skipping the balls"
  else
    for h in $BALLS; do
      msh="$OUTDIR/holed_ball_$h.msh"
      if [ ! -f "$msh" ]; then
        printf 'Include "%s";\nMesh.CharacteristicLengthMax = %s;\n' "$(cd "$(dirname "$GEO")" && pwd)/holed_ball.geo" "$h" > "$OUTDIR/holed_ball_$h.geo"
        note "meshing holed_ball.geo with gmsh -3 at size $h -> $msh"
        if ! gmsh -3 "$OUTDIR/holed_ball_$h.geo" -nt 1 -format msh41 -o "$msh" > "$OUTDIR/gmsh_$h.log" 2>&1; then
          note "gmsh failed at size $h (see $OUTDIR/gmsh_$h.log): skipping it"; rm -f "$msh"; continue
        fi
      fi
      CASES+=("$msh	holed_ball.geo (gmsh -3, size $h)	fixed")
    done
  fi
fi

CASES+=(${CASES_2D[@]+"${CASES_2D[@]}"})

elapsed_of_time_v() {  # seconds from /usr/bin/time -v's "Elapsed (wall clock) time (h:mm:ss or m:ss): ..."
  awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, p, ":"); s = 0; for (i = 1; i <= n; i++) s = s * 60 + p[i]; printf "%.3f", s }' "$1"
}
# run MESH_LABEL MODE RUN KIND FILE REPORT SECONDS STATUS: one line of runs.tsv
run() { printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$@" >> "$RUNS"; }

for c in "${CASES[@]}"; do
  IFS=$'\t' read -r in label modes <<< "$c"
  stem="$(basename "$in")"; stem="${stem%.*}"
  [[ "$label" == holed_ball* ]] && stem="$(basename "${in%.msh}")"
  [[ "$label" == peers/* ]] && stem="peers_$stem"
  note "== $label ($modes)"
  measured="$in"
  if grep -qi '^MSHID=' "$in" 2>/dev/null; then  # JIGSAW: meshio cannot read it
    measured="$OUTDIR/${stem}_input.vtk"
    "$DMO_BIN" convert "$in" "$measured" > "$OUTDIR/${stem}_convert.log" 2>&1 ||
      { note "dmo convert failed on $in (see $OUTDIR/${stem}_convert.log): skipping"; continue; }
  fi
  run "$label" - input input "$measured" - - ok
  for mode in $modes; do
    for polish in 0 default; do
      tag="${stem}_${mode}_p${polish}"
      out="$OUTDIR/$tag.vtk"; rep="$OUTDIR/$tag.json"; log="$OUTDIR/$tag.log"
      a=(optimize "$in" -o "$out" --report "$rep" -q)
      [ "$mode" = fixed ] && a+=(--boundary fixed)
      [ "$polish" = 0 ] && a+=(--polish 0)
      [ -n "$THREADS" ] && a+=(--threads "$THREADS")
      bmode="$mode"; [ "$mode" = surface ] && bmode=slide
      if [ "$polish" = 0 ]; then name="dmo --polish 0"; else name="dmo default"; fi
      rm -f "$out" "$rep" "$OUTDIR/$tag".r*.json
      rc=0; "$DMO_BIN" "${a[@]}" > "$log" 2>&1 || rc=$?
      if [ -f "$out" ] && [ -f "$rep" ]; then  # exit 5 still writes the output (inverted elements left)
        st=ok; [ "$rc" = 0 ] || st="exit $rc"
        reps="$rep"
        for ((k = 2; k <= REPEAT; k++)); do  # the same command again, for its time; the output must not change
          a2=("${a[@]}"); a2[3]="$OUTDIR/$tag.again.vtk"; a2[5]="$OUTDIR/$tag.r$k.json"
          "$DMO_BIN" "${a2[@]}" >> "$log" 2>&1 || true
          [ -f "$OUTDIR/$tag.r$k.json" ] && reps+=",$OUTDIR/$tag.r$k.json"
          cmp -s "$out" "$OUTDIR/$tag.again.vtk" || st="$st; run $k wrote a different output"
          rm -f "$OUTDIR/$tag.again.vtk"
        done
        run "$label" "$bmode" "$name" dmo "$out" "$reps" - "$st"
      else
        note "dmo failed on $label ($mode, polish $polish; exit $rc, see $log)"
        run "$label" "$bmode" "$name" dmo - - - "failed (exit $rc)"
      fi
    done
  done
  if [ "$HAVE_NETGEN" = 1 ] && [ "$modes" != surface ]; then
    out="$OUTDIR/${stem}_netgen.node"; tf="$OUTDIR/${stem}_netgen.time"; log="$OUTDIR/${stem}_netgen.log"
    rm -f "$out" "${out%.node}.ele"
    best=""
    for ((k = 1; k <= REPEAT; k++)); do
      if ! PEER_TIME_FILE="$tf" "$PEERS/run_netgen.sh" "$measured" "$out" --opt m --steps 10 > "$log" 2>&1; then best=failed; break; fi
      t="$(elapsed_of_time_v "$tf")"
      best="$(awk -v a="$best" -v b="$t" 'BEGIN { print (a == "" || b + 0 < a + 0) ? b : a }')"
    done
    if [ "$best" != failed ] && [ -f "$out" ]; then
      run "$label" "fixed (Netgen)" "Netgen m, 10 steps" netgen "$out" - "$best" ok
    else
      note "Netgen failed on $label (see $log)"
      run "$label" "fixed (Netgen)" "Netgen m, 10 steps" netgen - - - failed
    fi
  fi
done
RUN_SECONDS=$((SECONDS - START))

echo
echo "dmo: $DMO_BIN ($("$DMO_BIN" --version 2>/dev/null | head -n 1)), threads: ${THREADS:-default}; outputs in $OUTDIR"
echo
$PY "$(dirname "$0")/distribution/tabulate.py" "$RUNS" "$PEERS/measure.py"
echo
echo "Runs took ${RUN_SECONDS} s, the measurements $((SECONDS - START - RUN_SECONDS)) s."
