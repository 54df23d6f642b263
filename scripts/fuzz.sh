#!/usr/bin/env bash
# scripts/fuzz.sh: build the libFuzzer targets (preset `fuzz`, clang) and run each
# reader's fuzzer for a bounded time. Exits 1 if any target crashed (or leaked, ran
# out of memory or timed out), printing the reproducer files.
#
# Usage (from anywhere; works in the repository root):
#   scripts/fuzz.sh [--time S] [--no-build] [--work DIR] [--save-crashes] [TARGET ...]
#
#   --time S        seconds per target (-max_total_time; default 20, or $FUZZ_TIME)
#   --no-build      use the existing build/fuzz
#   --work DIR      corpora and artifacts (default out/fuzz; the corpora are kept between runs)
#   --save-crashes  also copy every reproducer to tests/data/bad/fuzz_<format>_<n>.<ext>
#                   (TetGen: split at the NUL into fuzz_tetgen_<n>.node and .ele)
#   --seeds-only D  write the seed corpus to D/<format>/ and exit (no build, no fuzzing)
#   TARGET          off obj ply stl medit gmsh jigsaw vtk vtu tetgen (default: all), with or without "fuzz_"
#
# Each target is seeded from tests/data/bad/<format>_*, tests/data/surface/*.<ext>,
# the small files in data/ and a tiny valid mesh per format written by this script
# (and, when a dmo CLI is built, its binary variants from `dmo convert`). The TetGen
# target reads "<.node text> NUL <.ele text>", so its seeds are .node/.ele pairs joined so.
# libFuzzer runs with -rss_limit_mb=2048 -timeout=10.
set -euo pipefail

die() { echo "fuzz.sh: $*" >&2; exit 2; }
note() { echo "fuzz.sh: $*" >&2; }

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

TIME="${FUZZ_TIME:-20}"
BUILD=1
WORK=out/fuzz
SAVE=0
SEEDS_ONLY=""
ALL=(off obj ply stl medit gmsh jigsaw vtk vtu tetgen)
TARGETS=()
while [ $# -gt 0 ]; do
  case "$1" in
    --time) [ $# -ge 2 ] || die "--time needs a value"; TIME="$2"; shift ;;
    --no-build) BUILD=0 ;;
    --work) [ $# -ge 2 ] || die "--work needs a value"; WORK="$2"; shift ;;
    --save-crashes) SAVE=1 ;;
    --seeds-only) [ $# -ge 2 ] || die "--seeds-only needs a directory"; SEEDS_ONLY="$2"; shift ;;
    -h|--help) sed -n '2,22p' "$0"; exit 0 ;;
    -*) die "unknown option $1 (see --help)" ;;
    *) t="${1#fuzz_}"
       case " ${ALL[*]} " in *" $t "*) TARGETS+=("$t") ;; *) die "unknown target '$1' (one of: ${ALL[*]})" ;; esac ;;
  esac
  shift
done
[ ${#TARGETS[@]} -gt 0 ] || TARGETS=("${ALL[@]}")
[[ "$TIME" =~ ^[0-9]+$ ]] && [ "$TIME" -gt 0 ] || die "--time must be a positive whole number of seconds (got '$TIME')"

[ -z "$SEEDS_ONLY" ] || BUILD=0
if [ "$BUILD" = 1 ]; then
  command -v clang++ >/dev/null 2>&1 || die "clang++ not found (apt-get install -y clang libclang-rt-dev libomp-dev)"
  note "building: cmake --preset fuzz && cmake --build --preset fuzz -j2"
  cmake --preset fuzz >/dev/null || die "cmake --preset fuzz failed"
  cmake --build --preset fuzz -j2 || die "cmake --build --preset fuzz failed"
fi
BIN="${FUZZ_BIN_DIR:-build/fuzz/fuzz}"  # FUZZ_BIN_DIR: other fuzzer binaries (e.g. for testing this script)
for t in "${TARGETS[@]}"; do
  [ -n "$SEEDS_ONLY" ] && break
  [ -x "$BIN/fuzz_$t" ] || die "$BIN/fuzz_$t not built (run without --no-build)"
done

ext_of() {  # format -> file extension used for seeds and saved reproducers
  case "$1" in
    medit) echo mesh ;; gmsh|jigsaw) echo msh ;; tetgen) echo node ;; *) echo "$1" ;;
  esac
}

# ---------------------------------------------------------------- seeds
SEEDS="$(mktemp -d /tmp/dmo-fuzz-seeds.XXXXXX)"
trap 'rm -rf "$SEEDS"' EXIT
for t in "${ALL[@]}"; do mkdir -p "$SEEDS/$t"; done

# Tiny valid meshes, one (or two) per format: 5 points, 2 tets (+ a boundary triangle),
# or 4 points, 2 triangles for the surface formats.
cat > "$SEEDS/off/tiny.off" <<'EOF'
OFF
4 2 0
0 0 0
1 0 0
1 1 0
0 1 0
3 0 1 2
3 0 2 3
EOF
cat > "$SEEDS/off/quad.off" <<'EOF'
OFF
# a quad and a comment
4 1 4
0 0 0
1 0 0
1 1 0
0 1 0
4 0 1 2 3
EOF
cat > "$SEEDS/obj/tiny.obj" <<'EOF'
# tiny
o tiny
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vt 0 0
vn 0 0 1
f 1/1/1 2/1/1 3/1/1
f -4 -2 -1
g quads
f 1 2 3 4
EOF
cat > "$SEEDS/ply/tiny.ply" <<'EOF'
ply
format ascii 1.0
comment tiny
element vertex 4
property float x
property float y
property float z
element face 2
property list uchar int vertex_indices
end_header
0 0 0
1 0 0
1 1 0
0 1 0
3 0 1 2
3 0 2 3
EOF
cat > "$SEEDS/stl/tiny.stl" <<'EOF'
solid tiny
facet normal 0 0 1
 outer loop
  vertex 0 0 0
  vertex 1 0 0
  vertex 1 1 0
 endloop
endfacet
facet normal 0 0 1
 outer loop
  vertex 0 0 0
  vertex 1 1 0
  vertex 0 1 0
 endloop
endfacet
endsolid tiny
EOF
cat > "$SEEDS/medit/tiny.mesh" <<'EOF'
MeshVersionFormatted 2
Dimension 3
Vertices
5
0 0 0 1
1 0 0 1
0 1 0 1
0 0 1 1
1 1 1 2
Tetrahedra
2
1 2 3 4 1
2 3 4 5 1
Triangles
1
1 2 3 7
Edges
1
1 2 3
Corners
1
1
Ridges
1
1
RequiredVertices
1
5
End
EOF
cat > "$SEEDS/gmsh/tiny22.msh" <<'EOF'
$MeshFormat
2.2 0 8
$EndMeshFormat
$PhysicalNames
1
3 1 "body"
$EndPhysicalNames
$Nodes
5
1 0 0 0
2 1 0 0
3 0 1 0
4 0 0 1
5 1 1 1
$EndNodes
$Elements
3
1 4 2 1 1 1 2 3 4
2 4 2 1 1 2 3 4 5
3 2 2 2 2 1 2 3
$EndElements
EOF
cat > "$SEEDS/gmsh/tiny41.msh" <<'EOF'
$MeshFormat
4.1 0 8
$EndMeshFormat
$Entities
0 0 0 1
1 0 0 0 1 1 1 0 0
$EndEntities
$Nodes
1 5 1 5
3 1 0 5
1
2
3
4
5
0 0 0
1 0 0
0 1 0
0 0 1
1 1 1
$EndNodes
$Elements
1 2 1 2
3 1 4 2
1 1 2 3 4
2 2 3 4 5
$EndElements
EOF
cat > "$SEEDS/jigsaw/tiny.msh" <<'EOF'
# tiny
MSHID=3;EUCLIDEAN-MESH
NDIMS=3
POINT=5
0;0;0;0
1;0;0;0
0;1;0;0
0;0;1;0
1;1;1;0
TRIA3=1
0;1;2;0
TRIA4=2
0;1;2;3;0
1;2;3;4;0
EOF
cat > "$SEEDS/jigsaw/tiny2d.msh" <<'EOF'
MSHID=3;EUCLIDEAN-MESH
NDIMS=2
POINT=4
0;0;0
1;0;0
1;1;0
0;1;0
TRIA3=2
0;1;2;0
0;2;3;0
EOF
cat > "$SEEDS/vtk/tiny.vtk" <<'EOF'
# vtk DataFile Version 3.0
tiny
ASCII
DATASET UNSTRUCTURED_GRID
POINTS 5 double
0 0 0
1 0 0
0 1 0
0 0 1
1 1 1
CELLS 3 14
4 0 1 2 3
4 1 2 3 4
3 0 1 2
CELL_TYPES 3
10
10
5
CELL_DATA 3
SCALARS quality double 1
LOOKUP_TABLE default
1 1 1
EOF
cat > "$SEEDS/vtu/tiny.vtu" <<'EOF'
<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian">
  <UnstructuredGrid>
    <Piece NumberOfPoints="5" NumberOfCells="2">
      <Points>
        <DataArray type="Float64" NumberOfComponents="3" format="ascii">0 0 0 1 0 0 0 1 0 0 0 1 1 1 1</DataArray>
      </Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="ascii">0 1 2 3 1 2 3 4</DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">4 8</DataArray>
        <DataArray type="UInt8" Name="types" format="ascii">10 10</DataArray>
      </Cells>
      <CellData Scalars="quality">
        <DataArray type="Float64" Name="quality" format="ascii">1 1</DataArray>
      </CellData>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
EOF
printf '%s\0%s' "$(printf '# tiny\n5 3 0 1\n1 0 0 0 0\n2 1 0 0 0\n3 0 1 0 0\n4 0 0 1 0\n5 1 1 1 1\n')" \
  "$(printf '2 4 1\n1 1 2 3 4 1\n2 2 3 4 5 1\n')" > "$SEEDS/tetgen/tiny.node"
printf '%s\0%s' "$(printf '5 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n4 1 1 1\n')" \
  "$(printf '2 4 0\n0 0 1 2 3\n1 1 2 3 4\n')" > "$SEEDS/tetgen/zero_based.node"

# Binary variants written by the dmo CLI, when one is built (optional).
DMO_CLI="${DMO:-}"
if [ -z "$DMO_CLI" ]; then
  for c in build/release/apps/dmo build/bench/apps/dmo build/ci/apps/dmo build/debug/apps/dmo; do
    if [ -x "$c" ]; then DMO_CLI="$c"; break; fi
  done
fi
if [ -n "$DMO_CLI" ] && [ -x "$DMO_CLI" ]; then
  note "writing binary seeds with $DMO_CLI convert"
  conv() { "$DMO_CLI" convert "$@" >/dev/null 2>&1 || note "  ($DMO_CLI convert $* failed; seed skipped)"; }
  conv "$SEEDS/off/tiny.off" "$SEEDS/ply/bin.ply" --binary
  conv "$SEEDS/off/tiny.off" "$SEEDS/stl/bin.stl" --binary
  conv "$SEEDS/off/tiny.off" "$SEEDS/obj/conv.obj"
  conv "$SEEDS/gmsh/tiny22.msh" "$SEEDS/gmsh/bin41.msh" --binary
  conv "$SEEDS/gmsh/tiny22.msh" "$SEEDS/gmsh/bin22.msh" --binary --msh-version 2.2
  conv "$SEEDS/gmsh/tiny22.msh" "$SEEDS/vtk/bin.vtk" --binary
  conv "$SEEDS/gmsh/tiny22.msh" "$SEEDS/vtu/conv.vtu"
  conv "$SEEDS/gmsh/tiny22.msh" "$SEEDS/medit/conv.mesh"
else
  note "no dmo CLI built: binary seeds from 'dmo convert' skipped (ASCII seeds only)"
fi

# The malformed-input corpus and the small valid files of the repository.
for t in "${ALL[@]}"; do
  [ "$t" = tetgen ] && continue
  e="$(ext_of "$t")"
  for f in tests/data/bad/"${t}"_* tests/data/bad/fuzz_"${t}"_* tests/data/surface/*."$e" data/*."$e"; do
    [ -f "$f" ] || continue
    [ "$(stat -c %s "$f")" -le 65536 ] || continue   # keep the inputs small (fast executions)
    cp "$f" "$SEEDS/$t/$(echo "$f" | tr '/' '_')"
  done
done
# Gmsh and JIGSAW share the .msh extension: keep each in its own target.
rm -f "$SEEDS"/gmsh/*jigsaw* "$SEEDS"/jigsaw/*gmsh* "$SEEDS"/jigsaw/data_*.msh
for node in tests/data/bad/tetgen_*.node tests/data/bad/fuzz_tetgen_*.node; do
  [ -f "$node" ] || continue
  ele="${node%.node}.ele"
  if [ -f "$ele" ]; then
    { cat "$node"; printf '\0'; cat "$ele"; } > "$SEEDS/tetgen/$(basename "$node")"
  else
    cp "$node" "$SEEDS/tetgen/$(basename "$node")"
  fi
done
for ele in tests/data/bad/tetgen_*.ele; do  # an .ele whose .node is valid
  [ -f "${ele%.ele}.node" ] && continue
  { printf '5 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 1 1 1\n'; printf '\0'; cat "$ele"; } > "$SEEDS/tetgen/$(basename "$ele")"
done

if [ -n "$SEEDS_ONLY" ]; then
  mkdir -p "$SEEDS_ONLY" && cp -r "$SEEDS"/. "$SEEDS_ONLY"/
  note "seeds written to $SEEDS_ONLY"
  exit 0
fi

# ---------------------------------------------------------------- run
mkdir -p "$WORK"
WORK="$(cd "$WORK" && pwd)"
FAILED=()
REPROS=()
SUMMARY=()
for t in "${TARGETS[@]}"; do
  corpus="$WORK/corpus/$t"; art="$WORK/artifacts/$t"; log="$WORK/fuzz_$t.log"
  mkdir -p "$corpus"
  rm -rf "$art"; mkdir -p "$art"
  nseeds="$(find "$SEEDS/$t" -type f | wc -l)"
  note "fuzz_$t: ${TIME}s, $nseeds seeds (+ $(find "$corpus" -type f | wc -l) kept corpus units), log $log"
  set +e
  "$BIN/fuzz_$t" -max_total_time="$TIME" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$art/" "$corpus" "$SEEDS/$t" > "$log" 2>&1
  rc=$?
  set -e
  stats="$(grep -E '^#[0-9]+.*(DONE|pulse|NEW|REDUCE)' "$log" | tail -n 1 | sed -E 's/^#([0-9]+)[[:space:]]+[A-Z]+[[:space:]]+/runs \1 /; s/ lim:.*//' || true)"
  arts=()
  while IFS= read -r -d '' f; do arts+=("$f"); done < <(find "$art" -type f ! -name 'slow-unit-*' -print0)
  if [ "$rc" -ne 0 ] || [ ${#arts[@]} -gt 0 ]; then
    FAILED+=("$t")
    SUMMARY+=("fuzz_$t: FAILED (exit $rc) $stats")
    note "fuzz_$t FAILED (exit $rc); log $log:"
    grep -E 'ERROR: |SUMMARY: |#[0-9]+ 0x[0-9a-f]+ in ' "$log" | head -n 16 >&2 || true
    for f in "${arts[@]}"; do
      REPROS+=("$t $f")
      echo "  reproducer: $f   (re-run: $BIN/fuzz_$t $f)" >&2
    done
  else
    SUMMARY+=("fuzz_$t: ok $stats")
  fi
done

echo
echo "fuzz.sh: ${TIME}s per target, corpora and logs in $WORK"
printf '  %s\n' "${SUMMARY[@]}"
if [ ${#FAILED[@]} -gt 0 ]; then
  echo "fuzz.sh: crashes in: ${FAILED[*]}"
  n=0
  for r in "${REPROS[@]}"; do
    t="${r%% *}"; f="${r#* }"
    echo "  reproducer ($t): $f"
    if [ "$SAVE" = 1 ]; then
      n=1
      e="$(ext_of "$t")"
      while [ -e "tests/data/bad/fuzz_${t}_$n.$e" ]; do n=$((n + 1)); done
      if [ "$t" = tetgen ]; then  # "<.node> NUL <.ele>" -> a .node/.ele pair
        /usr/bin/python3 -c 'import sys; d = open(sys.argv[1], "rb").read(); i = d.find(b"\0")
node, ele = (d, b"") if i < 0 else (d[:i], d[i + 1:])
open(sys.argv[2] + ".node", "wb").write(node); open(sys.argv[2] + ".ele", "wb").write(ele)' "$f" "tests/data/bad/fuzz_${t}_$n"
        echo "    saved as tests/data/bad/fuzz_${t}_$n.node + .ele"
      else
        cp "$f" "tests/data/bad/fuzz_${t}_$n.$e"
        echo "    saved as tests/data/bad/fuzz_${t}_$n.$e"
      fi
    fi
  done
  exit 1
fi
echo "fuzz.sh: no crashes"
