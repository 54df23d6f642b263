#!/usr/bin/env bash
# End-to-end checks of the dmo CLI: exit codes, atomic output, never
# overwriting the input, reports, thread-count invariance of output files,
# and rejection of every malformed file in tests/data/bad.
set -u
DMO="$1"
ROOT="$2"
DATA="$ROOT/data"
T="$(mktemp -d)"
trap 'rm -rf "$T"' EXIT
fails=0
check() {  # check NAME EXPECTED_RC CMD...
    local name="$1" want="$2"
    shift 2
    "$@" >"$T/out.txt" 2>"$T/err.txt"
    local rc=$?
    if [ "$rc" -ne "$want" ]; then
        echo "FAIL $name: exit $rc, expected $want"; cat "$T/err.txt"; fails=$((fails + 1))
    else
        echo "ok   $name"
    fi
}

check version 0 "$DMO" --version
check help 0 "$DMO" --help
check no-subcommand 2 "$DMO"
check unknown-option 2 "$DMO" optimize "$DATA/transition4to1.off" -o "$T/a.off" --bogus
check bad-metric 2 "$DMO" optimize "$DATA/transition4to1.off" -o "$T/a.off" --metric nope
check bad-grid 2 "$DMO" optimize "$DATA/transition4to1.off" -o "$T/a.off" --grid 1
check missing-input 3 "$DMO" optimize "$T/does-not-exist.off" -o "$T/a.off"
[ -e "$T/a.off" ] && { echo "FAIL: output written after a failure"; fails=$((fails + 1)); }

cp "$DATA/transition4to1.off" "$T/in.off"
sum_before=$(sha256sum "$T/in.off")
check refuse-overwrite 2 "$DMO" optimize "$T/in.off" -o "$T/in.off"
check refuse-overwrite-alias 2 "$DMO" optimize "$T/in.off" -o "$T/./in.off"
[ "$(sha256sum "$T/in.off")" = "$sum_before" ] || { echo "FAIL: input changed"; fails=$((fails + 1)); }

check unwritable-output 4 "$DMO" optimize "$T/in.off" -o "$T/no/such/dir/out.off"
check surface-on-tets-refused 2 "$DMO" optimize "$DATA/cube_tet.msh" -o "$T/c.msh" --surface sphere:0,0,0,1
check bad-surface-spec 2 "$DMO" optimize "$DATA/hemisphere.off" -o "$T/h.off" --surface torus:1

# Optimise with a report; the report must be JSON with the documented keys.
check optimize-report 0 "$DMO" optimize "$T/in.off" -o "$T/out.vtu" --report "$T/r.json" --iterations 5
if command -v python3 >/dev/null; then
    python3 - "$T/r.json" <<'PY' || fails=$((fails + 1))
import json, sys
r = json.load(open(sys.argv[1]))
for key in ("before", "after", "iterations", "options", "timing", "geometry"):
    assert key in r, key
for key in ("min", "mean", "percentiles", "inverted", "histogram"):
    assert key in r["before"] and key in r["after"], key
assert r["timing"]["seconds"] > 0 and r["timing"]["vertex_updates"] > 0
assert r["timing"]["optimizer_seconds"] <= r["timing"]["seconds"]
assert r["timing"]["write_seconds"] > 0 and r["timing"]["report_seconds"] > 0
assert r["after"]["min"] >= r["before"]["min"]
assert r["options"]["grid"] == 8 and r["options"]["depth"] == 3
# The set-up by phase: named, in order, together within the set-up time.
phases = r["setup_phases"]
assert phases["order"][:2] == ["validate_renumber", "topology"], phases
assert set(phases["order"]) == set(phases["seconds"])
assert sum(phases["seconds"].values()) <= r["timing"]["setup_seconds"] * 1.001 + 1e-6
assert r["memory"]["allocator"] in ("mimalloc (large OS pages)", "mimalloc", "system malloc")
print("ok   report-keys")
PY
fi
ls -a "$T" | grep -q '\.tmp' && { echo "FAIL: temporary file left behind"; fails=$((fails + 1)); }

# Identical output files for 1 and 2 threads: triangles, quads, tets.
for mesh in transition4to1.off lquad_jittered.off cube_tet.msh; do
    ext="${mesh##*.}"
    check "threads1-$mesh" 0 "$DMO" optimize "$DATA/$mesh" -o "$T/t1.$ext" --threads 1 --iterations 4 -q
    check "threads2-$mesh" 0 "$DMO" optimize "$DATA/$mesh" -o "$T/t2.$ext" --threads 2 --iterations 4 -q
    cmp -s "$T/t1.$ext" "$T/t2.$ext" && echo "ok   identical-$mesh" || { echo "FAIL identical-$mesh"; fails=$((fails + 1)); }
done

# The allocator's pages (the tool restarts itself with 2 MiB pages unless the
# variable is set) change nothing in the result.
allocator() { python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['memory']['allocator'])" "$1"; }
check pages-default 0 env -u MIMALLOC_LARGE_OS_PAGES "$DMO" optimize "$DATA/cube_tet.msh" -o "$T/p1.msh" --iterations 4 -q --report "$T/p1.json"
check pages-small 0 env MIMALLOC_LARGE_OS_PAGES=0 "$DMO" optimize "$DATA/cube_tet.msh" -o "$T/p0.msh" --iterations 4 -q --report "$T/p0.json"
cmp -s "$T/p1.msh" "$T/p0.msh" && echo "ok   identical-pages" || { echo "FAIL identical-pages"; fails=$((fails + 1)); }
if command -v python3 >/dev/null; then
    a1=$(allocator "$T/p1.json"); a0=$(allocator "$T/p0.json")
    case "$a1/$a0" in
        "mimalloc (large OS pages)/mimalloc" | "system malloc/system malloc") echo "ok   allocator ($a1)" ;;
        *) echo "FAIL allocator: '$a1' by default, '$a0' with MIMALLOC_LARGE_OS_PAGES=0"; fails=$((fails + 1)) ;;
    esac
fi

check quality-json 0 "$DMO" quality "$DATA/cube_tet.msh" --json --worst 3

# The report's "before" (taken from the optimizer's own evaluation of the
# input) is what `dmo quality` says of the input, and its "after" (for tets and
# planar meshes the optimizer's final values) what it says of the output
# (written as .vtk: full precision): tets, surface and planar triangles, quads.
for mesh in cube_tet.msh hemisphere.off annulus_jittered.off lquad_jittered.off; do
    check "before-$mesh" 0 "$DMO" optimize "$DATA/$mesh" -o "$T/b.vtk" --iterations 2 -q --report "$T/b.json"
    "$DMO" quality "$DATA/$mesh" --json >"$T/q.json" 2>/dev/null
    "$DMO" quality "$T/b.vtk" --json >"$T/qa.json" 2>/dev/null
    if command -v python3 >/dev/null; then
        python3 - "$T/b.json" "$T/q.json" "$T/qa.json" "$mesh" <<'PY' || fails=$((fails + 1))
import json, sys
report = json.load(open(sys.argv[1]))
for side, path in (("before", sys.argv[2]), ("after", sys.argv[3])):
    ours, quality = report[side], json.load(open(path))
    shared = [k for k in ours if k in quality]
    assert {"min", "mean", "percentiles", "histogram", "inverted"} <= set(shared), shared
    for k in shared:
        assert ours[k] == quality[k], (sys.argv[4], side, k, ours[k], quality[k])
assert report["after"] != report["before"], sys.argv[4]
print("ok   before-and-after-equal-quality", sys.argv[4])
PY
    fi
done
check convert 0 "$DMO" convert "$DATA/cube_tet.msh" "$T/c.mesh"

# Every malformed input: exit 3, a message naming the file, no output, no crash.
for bad in "$ROOT"/tests/data/bad/*; do
    name=$(basename "$bad")
    case "$name" in *.ele) continue ;; esac
    timeout 20 "$DMO" convert "$bad" "$T/bad_out.vtk" >/dev/null 2>"$T/err.txt"
    rc=$?
    if [ "$rc" -ne 3 ] || [ -e "$T/bad_out.vtk" ] || ! grep -q "$name\|error" "$T/err.txt"; then
        echo "FAIL bad-input $name: exit $rc"; cat "$T/err.txt"; fails=$((fails + 1)); rm -f "$T/bad_out.vtk"
    fi
done
echo "bad-input corpus checked"

echo "$fails failure(s)"
[ "$fails" -eq 0 ]
