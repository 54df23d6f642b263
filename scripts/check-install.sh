#!/usr/bin/env bash
# Checks what `cmake --install` and `pip install` deliver, into temporary places:
#  1. installs the build tree (default build/ci, built if needed) into a prefix
#     and checks the files: library, headers, CMake package, pkg-config file,
#     CLI, man page, bash completion;
#  2. builds tests/install_consumer against it (find_package(dmo), dmo::dmo)
#     and runs it;
#  3. compiles and runs a one-file program with `pkg-config --cflags --libs dmo`;
#  4. copies the files git tracks or would track (the working tree as a clean
#     clone would have it: no build outputs or other ignored files)
#     and installs the Python module from it into a virtual environment with
#     Debian's pip, offline, then runs the Python tests against it.
# Usage: scripts/check-install.sh [BUILD_DIR]   (--no-python skips step 4)
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON_CHECK=1
BUILD="build/ci"
for arg in "$@"; do
    case $arg in
        --no-python) PYTHON_CHECK=0 ;;
        -*) echo "usage: $0 [--no-python] [BUILD_DIR]" >&2; exit 2 ;;
        *) BUILD="$arg" ;;
    esac
done
T="$(mktemp -d)"
trap 'rm -rf "$T"' EXIT
step() { echo "== $*"; }
fail() { echo "FAIL: $*" >&2; exit 1; }

if [ ! -f "$BUILD/CMakeCache.txt" ]; then
    [ "$BUILD" = build/ci ] || fail "$BUILD is not a configured build tree"
    cmake --preset ci >/dev/null
fi
step "build and install $BUILD into a temporary prefix"
cmake --build "$BUILD" --target dmo_optimizer dmo_io dmo_cli -j2 >/dev/null
PREFIX="$T/prefix"
cmake --install "$BUILD" --prefix "$PREFIX" >"$T/install.log"
libdir="$(dirname "$(find "$PREFIX" -name libdmo_mesh.a | head -n 1)")"
for layer in mesh metrics geometry io surface optimizer; do
    [ -f "$libdir/libdmo_$layer.a" ] || fail "not installed: libdmo_$layer.a"
done
for f in "$libdir/cmake/dmo/dmoConfig.cmake" "$libdir/cmake/dmo/dmoConfigVersion.cmake" \
         "$libdir/cmake/dmo/dmoTargets.cmake" "$libdir/pkgconfig/dmo.pc" \
         "$PREFIX/bin/dmo" "$PREFIX/share/man/man1/dmo.1" "$PREFIX/share/bash-completion/completions/dmo"; do
    [ -f "$f" ] || fail "not installed: ${f#"$PREFIX"/}"
done
for h in include/dmo/*.hpp; do
    cmp -s "$h" "$PREFIX/$h" || fail "header not installed: $h"
done
"$PREFIX/bin/dmo" --version
"$PREFIX/bin/dmo" quality data/transition4to1.off --histogram 0 >/dev/null
bash -c "source '$PREFIX/share/bash-completion/completions/dmo' && complete -p dmo" >/dev/null \
    || fail "the bash completion does not register for dmo"

step "CMake consumer (find_package(dmo), dmo::dmo)"
cmake -S tests/install_consumer -B "$T/consumer" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$PREFIX" >"$T/consumer.log" || { cat "$T/consumer.log"; fail "consumer configure"; }
grep -q "dmo 0\..* from $PREFIX/" "$T/consumer.log" || { cat "$T/consumer.log"; fail "dmo not found in the prefix"; }
cmake --build "$T/consumer" -j2 >/dev/null
"$T/consumer/consumer" "$T/grid.msh"

step "pkg-config consumer"
export PKG_CONFIG_PATH="$libdir/pkgconfig"
pkg-config --validate dmo
flags="$(pkg-config --cflags --libs dmo)"
echo "pkg-config --cflags --libs dmo: $flags"
cat >"$T/pc.cpp" <<'CPP'
#include <dmo/io.hpp>
#include <dmo/optimize.hpp>
#include <cstdio>
int main(int argc, char** argv) {
    if (argc != 2) return 2;
    dmo::Mesh mesh = dmo::read_mesh(argv[1]);
    const dmo::OptimizeReport report = dmo::optimize(mesh).report;
    std::printf("%zu sweeps, %zu inverted\n", static_cast<std::size_t>(report.iterations), report.inverted_after);
    return report.iterations > 0 ? 0 : 1;
}
CPP
# shellcheck disable=SC2086 # the flags are words
g++ -std=c++20 -O1 "$T/pc.cpp" -o "$T/pc" $flags
"$T/pc" data/cube_tet.msh

if [ "$PYTHON_CHECK" = 1 ]; then
    step "pip install . from a clean copy of the repository, offline"
    mkdir "$T/src"
    git ls-files -z --cached --others --exclude-standard | tar --null -T - --ignore-failed-read -cf - 2>/dev/null | tar -xf - -C "$T/src"
    /usr/bin/python3 -m venv --system-site-packages "$T/venv"
    # Rebuilt objects are reused across runs where ccache is installed.
    if command -v ccache >/dev/null && [ -z "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ]; then
        export CMAKE_CXX_COMPILER_LAUNCHER=ccache CCACHE_BASEDIR="$T"
    fi
    (cd "$T/src" && CMAKE_BUILD_PARALLEL_LEVEL=2 "$T/venv/bin/pip" install --no-build-isolation --no-index . \
        >"$T/pip.log" 2>&1) || { tail -n 40 "$T/pip.log"; fail "pip install"; }
    rm -rf "$T/src"  # the module must not need its sources
    (cd "$T" && "$T/venv/bin/python" -c "import dmo, sys; print('dmo', dmo.__version__, 'from', dmo.__file__); \
sys.exit(not dmo.__file__.startswith('$T/venv/'))") || fail "dmo not imported from the virtual environment"
    "$T/venv/bin/python" tests/python/test_bindings.py >"$T/python.log" 2>&1 \
        || { cat "$T/python.log"; fail "Python tests against the installed module"; }
    tail -n 3 "$T/python.log"
fi
echo "install checks passed"
