#!/usr/bin/env bash
# Thread-count invariance on a folded mesh: the output of --threads 1 and of
# N reruns with --threads 2 must be byte-identical.
# usage: bench/folded/rerun_threads.sh DMO MESH [RUNS] [COUNT] [SEED]
set -eu
DMO="$1"; MESH="$2"; RUNS="${3:-100}"; COUNT="${4:-5}"; SEED="${5:-1}"
HERE="$(cd "$(dirname "$0")" && pwd)"
T="$(mktemp -d)"; trap 'rm -rf "$T"' EXIT
"$DMO" convert "$MESH" "$T/in.vtk"
"$HERE/fold_mesh.py" "$T/in.vtk" "$T/folded.vtk" --count "$COUNT" --mode displace --where interior --seed "$SEED" >/dev/null
"$DMO" optimize "$T/folded.vtk" -o "$T/one.vtk" --threads 1 -q || true
ref=$(sha256sum <"$T/one.vtk")
differ=0
for i in $(seq "$RUNS"); do
    "$DMO" optimize "$T/folded.vtk" -o "$T/two.vtk" --threads 2 -q || true
    [ "$(sha256sum <"$T/two.vtk")" = "$ref" ] || differ=$((differ + 1))
done
echo "$(basename "$MESH"): $COUNT vertices displaced by 3x (seed $SEED): $differ of $RUNS reruns with 2 threads differ from 1 thread"
[ "$differ" -eq 0 ]
