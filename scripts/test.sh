#!/usr/bin/env bash
# Builds the CI preset (Release, warnings as errors) and runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset ci >/dev/null
cmake --build --preset ci -j2
ctest --preset ci -j2 --timeout 900
