#!/usr/bin/env bash
# Remakes the pictures of the HTML plot reports in this folder: dmo optimize
# --plot FILE.html on two of the shared meshes, photographed by headless
# Chromium. Run from anywhere after building (default: build/ci/apps/dmo).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
DMO="${1:-$ROOT/build/ci/apps/dmo}"
CHROMIUM="${DMO_CHROMIUM:-$(command -v chromium)}"
T="$(mktemp -d)"
trap 'rm -rf "$T"' EXIT
cd "$ROOT"
for mesh in rocker-arm.off cube_tet.msh; do
    name="${mesh%.*}"
    "$DMO" optimize "../shared/meshes/$mesh" -o "$T/$name.vtu" -q --threads 1 --plot "$T/$name.html"
    "$CHROMIUM" --headless=new --disable-gpu --no-sandbox --user-data-dir="$T/chromium" --no-first-run --hide-scrollbars \
        --window-size=1000,1560 --screenshot="$ROOT/docs/pictures/report-$name.png" "file://$T/$name.html" 2>/dev/null
done
ls -l "$ROOT"/docs/pictures/*.png
