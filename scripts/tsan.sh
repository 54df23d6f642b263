#!/usr/bin/env bash
# ThreadSanitizer run of the multi-threaded tests: clang with LLVM's OpenMP
# runtime and its Archer tool (which tells TSan about OpenMP's barriers),
# both from Debian's libomp-14-dev. Exits non-zero on any reported race.
# usage: scripts/tsan.sh [gtest filter]
set -euo pipefail
cd "$(dirname "$0")/.."
FILTER="${1:-*Folded*:Untangling.*:Optimizer.*:SurfaceOptimize.*:GivenSurface.*:FastPath.*:FeatureDetection.*}"
cmake --preset tsan >/dev/null
cmake --build --preset tsan -j2 --target dmo_tests
ARCHER=$(ls /usr/lib/llvm-*/lib/libarcher.so 2>/dev/null | head -1)
[ -n "$ARCHER" ] || { echo "libarcher.so not found (apt-get install libomp-14-dev)"; exit 2; }
export OMP_TOOL_LIBRARIES="$ARCHER" OMP_NUM_THREADS=2
export TSAN_OPTIONS="ignore_noninstrumented_modules=1 halt_on_error=1 exitcode=66 ${TSAN_OPTIONS:-}"
./build/tsan/tests/dmo_tests --gtest_filter="$FILTER" --gtest_brief=1
echo "ThreadSanitizer: no data race in the tests run"
