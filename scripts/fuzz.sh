#!/usr/bin/env bash
# Fuzzes each reader with libFuzzer (preset `fuzz`, clang) for a bounded time,
# one target after the other, over a working copy of its seeds (fuzz/corpus/<t>,
# fuzz/crashes/<t>, tests/data/bad/<t>_*) in out/fuzz/<t>/. A crash, leak,
# out-of-memory or timeout is copied to fuzz/crashes/<t>/ (replayed by ctest
# from then on) and makes the script exit 1.
#
#   scripts/fuzz.sh [--time S] [--no-build] [TARGET ...]
#     --time S     seconds per target (default 60, or $FUZZ_TIME)
#     --no-build   use the existing build/fuzz
#     TARGET       off obj ply stl medit gmsh jigsaw vtk vtu tetgen (default: all)
set -euo pipefail
die() { echo "fuzz.sh: $*" >&2; exit 2; }
cd "$(dirname "${BASH_SOURCE[0]}")/.."

TIME="${FUZZ_TIME:-60}"
BUILD=1
ALL=(off obj ply stl medit gmsh jigsaw vtk vtu tetgen)
TARGETS=()
while [ $# -gt 0 ]; do
  case "$1" in
    --time) [ $# -ge 2 ] || die "--time needs a value"; TIME="$2"; shift ;;
    --no-build) BUILD=0 ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    -*) die "unknown option $1" ;;
    *) case " ${ALL[*]} " in *" $1 "*) TARGETS+=("$1") ;; *) die "unknown target '$1' (one of: ${ALL[*]})" ;; esac ;;
  esac
  shift
done
[ ${#TARGETS[@]} -gt 0 ] || TARGETS=("${ALL[@]}")
[[ "$TIME" =~ ^[1-9][0-9]*$ ]] || die "--time must be a positive whole number of seconds (got '$TIME')"

if [ "$BUILD" = 1 ]; then
  command -v clang++ >/dev/null || die "clang++ not found (apt-get install -y clang libclang-rt-14-dev)"
  cmake --preset fuzz >/dev/null && cmake --build --preset fuzz -j2 || die "building the fuzz preset failed"
fi

failed=()
for t in "${TARGETS[@]}"; do
  bin="build/fuzz/fuzz/fuzz_$t" work="out/fuzz/$t"
  [ -x "$bin" ] || die "$bin not built (run without --no-build)"
  rm -rf "$work"; mkdir -p "$work/corpus" "$work/artifacts"
  cp fuzz/corpus/"$t"/* "$work/corpus/"
  [ ! -d "fuzz/crashes/$t" ] || cp fuzz/crashes/"$t"/* "$work/corpus/"
  for f in tests/data/bad/"$t"_*; do
    [ -f "$f" ] || continue
    case "$f" in
      *.ele) [ -f "${f%.ele}.node" ] || cp "$f" "$work/corpus/" ;;
      *.node) if [ -f "${f%.node}.ele" ]; then  # TetGen inputs: "<.node> NUL <.ele>"
                { cat "$f"; printf '\0'; cat "${f%.node}.ele"; } > "$work/corpus/$(basename "$f")"
              else cp "$f" "$work/corpus/"; fi ;;
      *) cp "$f" "$work/corpus/" ;;
    esac
  done
  rc=0
  "$bin" -max_total_time="$TIME" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$work/artifacts/" "$work/corpus" > "$work/log.txt" 2>&1 || rc=$?
  stats="$(grep -E '^#[0-9]+' "$work/log.txt" | tail -n 1 |
           sed -E 's/^#([0-9]+)[^c]*cov: ([0-9]+) ft: ([0-9]+) corp: ([^ ]+).*/\1 runs, \2 edges, \3 features, corpus \4/' || true)"
  found=()
  for f in "$work"/artifacts/*; do
    case "$(basename "$f")" in crash-*|leak-*|oom-*|timeout-*) found+=("$f") ;; esac
  done
  if [ "$rc" -ne 0 ] || [ ${#found[@]} -gt 0 ]; then
    failed+=("$t")
    echo "fuzz_$t: FAILED (exit $rc${stats:+; $stats}), log $work/log.txt"
    grep -E 'ERROR: |SUMMARY: ' "$work/log.txt" | head -n 4 || true
    mkdir -p "fuzz/crashes/$t"
    for f in "${found[@]}"; do
      cp "$f" "fuzz/crashes/$t/"
      echo "  reproducer fuzz/crashes/$t/$(basename "$f")  (re-run: $bin $f)"
    done
  else
    echo "fuzz_$t: ok ($stats)"
  fi
done
[ ${#failed[@]} -eq 0 ] || { echo "fuzz.sh: crashes in: ${failed[*]}"; exit 1; }
