#!/usr/bin/env bash
# Builds Release and optimises the bundled example mesh, printing quality before and after.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset release -DDMO_BUILD_BENCH=OFF >/dev/null
cmake --build --preset release -j2 --target dmo_cli
mkdir -p out
./build/release/apps/dmo optimize data/transition4to1.off -o out/transition4to1_optimized.vtu --report out/transition4to1_report.json
