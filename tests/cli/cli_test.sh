#!/usr/bin/env bash
# End-to-end checks of the dmo CLI: exit codes, atomic output, never
# overwriting the input, reports, thread-count invariance of output files,
# and rejection of every malformed file in tests/data/bad.
set -u
DMO="$1"
ROOT="$2"
PYMOD="${3:-}"  # the Python module's folder (dmo.OPTIONS, the option table), when built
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
# check_error NAME EXPECTED_RC TEXT CMD...: also the message starts with "dmo: error:" and contains TEXT.
check_error() {
    local name="$1" want="$2" text="$3"
    shift 3
    check "$name" "$want" "$@"
    if ! head -1 "$T/err.txt" | grep -q '^dmo: error: '; then
        echo "FAIL $name: message does not start with 'dmo: error:'"; cat "$T/err.txt"; fails=$((fails + 1))
    elif ! grep -qF -- "$text" "$T/err.txt"; then
        echo "FAIL $name: message does not say '$text'"; cat "$T/err.txt"; fails=$((fails + 1))
    fi
}

check version 0 "$DMO" --version
check help 0 "$DMO" --help
check_error no-subcommand 2 "A subcommand is required" "$DMO"
check_error unknown-option 2 "argument was not expected: --bogus" "$DMO" optimize "$DATA/transition4to1.off" -o "$T/a.off" --bogus
check_error bad-metric 2 "unknown metric 'nope'" "$DMO" optimize "$DATA/transition4to1.off" -o "$T/a.off" --metric nope
check_error bad-grid 2 "--grid must be within [3, 64] (got 1)" "$DMO" optimize "$DATA/transition4to1.off" -o "$T/a.off" --grid 1
check_error missing-input 3 "$T/does-not-exist.off: cannot open for reading" "$DMO" optimize "$T/does-not-exist.off" -o "$T/a.off"
[ -e "$T/a.off" ] && { echo "FAIL: output written after a failure"; fails=$((fails + 1)); }

cp "$DATA/transition4to1.off" "$T/in.off"
sum_before=$(sha256sum "$T/in.off")
check_error refuse-overwrite 2 "output '$T/in.off' is the input file" "$DMO" optimize "$T/in.off" -o "$T/in.off"
check_error refuse-overwrite-alias 2 "output '$T/./in.off' is the input file" "$DMO" optimize "$T/in.off" -o "$T/./in.off"
[ "$(sha256sum "$T/in.off")" = "$sum_before" ] || { echo "FAIL: input changed"; fails=$((fails + 1)); }

check_error unwritable-output 4 "$T/no/such/dir/out.off: cannot create a temporary file in '$T/no/such/dir'" "$DMO" optimize "$T/in.off" -o "$T/no/such/dir/out.off"
check_error surface-on-tets-refused 2 "a given surface applies to surface meshes only (this mesh is a volume mesh)" "$DMO" optimize "$DATA/cube_tet.msh" -o "$T/c.msh" --surface sphere:0,0,0,1
check_error bad-surface-spec 2 "--surface 'torus:1': unknown surface" "$DMO" optimize "$DATA/hemisphere.off" -o "$T/h.off" --surface torus:1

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

# Every invalid value: exit 2 and a message naming the option.
H="$DATA/hemisphere.off"
for bad in "--focus -1:--focus" "--stall-sweeps -1:--stall-sweeps" "--min-feature-edges -1:--min-feature-edges" \
           "--histogram -1:--histogram" "--histogram 1000000000:--histogram" "--boundary=:--boundary" \
           "--depth 1000:--depth" "--tolerance nan:--tolerance" \
           "--iterations -1:--iterations" "--threads -2:--threads" "--surface-tolerance 0:--surface-tolerance"; do
    args="${bad%:*}"; word="${bad##*:}"
    # shellcheck disable=SC2086
    check "invalid $args" 2 "$DMO" optimize "$H" -o "$T/v.off" $args
    grep -qF -- "$word" "$T/err.txt" || { echo "FAIL invalid $args: message does not name '$word'"; fails=$((fails + 1)); }
done

# The option table (dmo.OPTIONS) against the command line: every flag in --help
# with its help text and default, every entry in the report's options with its
# default, every number just outside its range refused naming its flag.
if [ -n "$PYMOD" ] && PYTHONPATH="$PYMOD" /usr/bin/python3 -c "import dmo" 2>/dev/null; then
    PYTHONPATH="$PYMOD" /usr/bin/python3 - "$DMO" "$H" "$T" <<'PY' && echo "ok   option-table" || { echo "FAIL option-table"; fails=$((fails + 1)); }
import dmo, json, subprocess, sys
exe, mesh, tmp = sys.argv[1:4]
run = lambda *args: subprocess.run([exe, "optimize", mesh, "-o", f"{tmp}/table.off", *args], capture_output=True, text=True)
lines = subprocess.run([exe, "optimize", "--help"], capture_output=True, text=True, check=True).stdout.splitlines()
flagged = [e for e in dmo.OPTIONS if e["flag"]]
assert len(flagged) >= 19, len(flagged)
# A flag's line, with its description (the next line when the flag is long).
described = {l.split()[0]: (l if len(l.split()) > 2 else l + " " + n.strip()).rstrip() for l, n in zip(lines, lines[1:] + [""]) if l.startswith("  -")}
for e in flagged:
    assert described.get(e["flag"], "").endswith(" " + e["cli_help"]), (e["flag"], e["cli_help"], described.get(e["flag"]))
assert run("-q", "--report", f"{tmp}/table.json").returncode == 0
options = json.load(open(f"{tmp}/table.json"))["options"]
assert set(options) == {e["key"] for e in dmo.OPTIONS}, set(options) ^ {e["key"] for e in dmo.OPTIONS}
for e in dmo.OPTIONS:
    assert options[e["key"]] == (e["default"] if e["name"] != "surface" else "estimated"), (e["key"], options[e["key"]])
for e in flagged:
    if e["type"] == "bool":
        assert run("-q", "--iterations", "1", e["flag"], "--report", f"{tmp}/flag.json").returncode == 0
        assert json.load(open(f"{tmp}/flag.json"))["options"][e["key"]] == (not e["default"]), e["flag"]
    if e["type"] not in ("int", "float"):
        continue
    step = 1 if e["type"] == "int" else max(1e-3 * (e["max"] - e["min"]), 1e-9)
    for bad in (e["min"] - step, e["max"] + step):
        value = str(int(bad)) if e["type"] == "int" else repr(bad)
        r = run(f"{e['flag']}={value}")
        assert r.returncode == 2 and r.stderr.startswith(f"dmo: error: {e['flag']} must be within ["), (e["flag"], value, r)
PY
else
    echo "skip option-table: Python module not built"
fi

# Error messages: "dmo: error:" first, did-you-mean for near misses only.
check_error typo-option 2 "did you mean --grid for --gird?" "$DMO" optimize "$H" -o "$T/v.off" --gird 3
check_error typo-option-value 2 "did you mean --tolerance for --tolerence?" "$DMO" optimize "$H" -o "$T/v.off" --tolerence=1
check_error far-option 2 "--bogus" "$DMO" optimize "$H" -o "$T/v.off" --bogus
grep -q "did you mean" "$T/err.txt" && { echo "FAIL far-option: a suggestion for --bogus"; fails=$((fails + 1)); }
check_error typo-quality-option 2 "did you mean --json for --jsn?" "$DMO" quality "$H" --jsn
check_error typo-subcommand 2 "unknown subcommand 'optimise' (did you mean 'optimize'?)" "$DMO" optimise "$H" -o "$T/v.off"
check_error far-subcommand 2 "unknown subcommand 'frobnicate' (subcommands: optimize, quality, convert)" "$DMO" frobnicate
check_error missing-value 2 "--grid" "$DMO" optimize "$H" -o "$T/v.off" --grid
check_error missing-file-message 3 "does-not-exist.off" "$DMO" optimize "$T/does-not-exist.off" -o "$T/v.off"
check_error directory-input 3 "$T: is a directory" "$DMO" optimize "$T" -o "$T/v.off"
check_error directory-input-format 3 "$T: is a directory" "$DMO" convert "$T" "$T/v.off" --format off
check_error unknown-input-extension 2 "supported: .off, .obj, .ply, .stl, .mesh, .msh" "$DMO" quality "$T/mesh.xyz"
check_error unknown-output-extension 2 "or name the format with --output-format" "$DMO" convert "$H" "$T/mesh.xyz"
# ... before the input is read (a missing input would be exit 3).
check_error unknown-output-extension-early 2 "supported: .off" "$DMO" optimize "$T/does-not-exist.off" -o "$T/mesh.xyz"

# --report -: the JSON on standard output, the summary on standard error.
check report-stdout 0 "$DMO" optimize "$H" -o "$T/rs.off" --iterations 2 --report -
python3 -c "import json,sys; r=json.load(open(sys.argv[1])); assert r['options']['iterations'] == 2" "$T/out.txt" \
    && grep -q "^wrote $T/rs.off" "$T/err.txt" && echo "ok   report-stdout-json" || { echo "FAIL report-stdout-json"; fails=$((fails + 1)); }
check_error report-and-mesh-stdout 2 "--report - and -o - would both write to standard output" \
    "$DMO" optimize "$H" -o - --output-format off --report -
[ -s "$T/out.txt" ] && { echo "FAIL report-and-mesh-stdout: something written"; fails=$((fails + 1)); }

# The report's path is checked before the optimisation: nothing is written.
rm -f "$T/early.off"
check_error report-no-dir 2 "directory '$T/no/such' does not exist" "$DMO" optimize "$H" -o "$T/early.off" --report "$T/no/such/r.json"
check_error report-is-input 2 "is the input file" "$DMO" optimize "$T/in.off" -o "$T/early.off" --report "$T/./in.off"
check_error report-is-output 2 "is also the output mesh" "$DMO" optimize "$H" -o "$T/early.off" --report "$T/early.off"
check_error report-is-directory 2 "is a directory" "$DMO" optimize "$H" -o "$T/early.off" --report "$T"
if [ "$(id -u)" -ne 0 ]; then  # root may write anywhere
    mkdir "$T/locked" && chmod a-w "$T/locked"
    check_error report-unwritable 2 "is not writable" "$DMO" optimize "$H" -o "$T/early.off" --report "$T/locked/r.json"
fi
[ -e "$T/early.off" ] && { echo "FAIL report checks: output written before the report path was refused"; fails=$((fails + 1)); }
[ "$(sha256sum "$T/in.off")" = "$sum_before" ] || { echo "FAIL: input changed by a report"; fails=$((fails + 1)); }
check_error invalid-surface-nan 2 "--surface 'sphere:nan,0,0,1': 'nan' is not a finite number" "$DMO" optimize "$H" -o "$T/v.off" --surface sphere:nan,0,0,1
check_error invalid-quality-histogram 2 "--histogram must be within [0, 10000] (got -1)" "$DMO" quality "$H" --histogram -1

# Non-finite and overflowing coordinates, devices as input: exit 3 naming the file.
printf 'OFF\n3 1 0\n0 0 0\n1e308 0 0\n0 1 0\n3 0 1 2\n' >"$T/huge.off"
check_error huge-coordinate 3 "$T/huge.off: vertex 2 has a coordinate of magnitude above 1e100" "$DMO" optimize "$T/huge.off" -o "$T/h.off"
check_error device-input 3 "/dev/zero: is a device or socket, not a mesh file" timeout 20 "$DMO" optimize /dev/zero --format off -o "$T/z.off"

# Folded inputs: the centre of a 3x3 grid mirrored out of its ring is untangled
# (exit 0); a folded triangle whose vertices are all fixed stays and is listed (exit 5).
cat >"$T/fold.off" <<'MESH'
OFF
9 8 0
0 0 0
1 0 0
2 0 0
0 1 0
2.6 1.3 0
2 1 0
0 2 0
1 2 0
2 2 0
3 0 1 4
3 0 4 3
3 1 2 5
3 1 5 4
3 3 4 7
3 3 7 6
3 4 5 8
3 4 8 7
MESH
check folded-untangled 0 "$DMO" optimize "$T/fold.off" -o "$T/unfold.off" --boundary fixed --report "$T/fold.json"
python3 -c "import json,sys; r=json.load(open(sys.argv[1]))['inverted']; assert r['before']>0 and r['after']==0 and r['untangled']==r['before'], r" "$T/fold.json" \
    && echo "ok   folded-report" || { echo "FAIL folded-report"; fails=$((fails + 1)); }
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n-0.5 -0.5 0\n3 0 1 2\n3 0 2 3\n' >"$T/stuck.off"
check folded-stuck 5 "$DMO" optimize "$T/stuck.off" -o "$T/stuck_out.off" --boundary fixed
grep -q "remain" "$T/err.txt" || { echo "FAIL folded-stuck: remaining elements not listed"; fails=$((fails + 1)); }
[ -e "$T/stuck_out.off" ] || { echo "FAIL folded-stuck: no output"; fails=$((fails + 1)); }
# dmo quality --json names the inverted elements as the report does those that remain.
"$DMO" optimize "$T/stuck.off" -o "$T/stuck_out2.off" --boundary fixed -q --report "$T/stuck.json" 2>/dev/null
"$DMO" quality "$T/stuck_out2.off" --json >"$T/stuck_quality.json"
python3 -c "
import json, sys
r, q = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert q['inverted'] == len(q['inverted_elements']) > 0, q
assert q['inverted_elements'] == r['inverted']['remaining_elements'], (q['inverted_elements'], r['inverted'])
" "$T/stuck.json" "$T/stuck_quality.json" && echo "ok   quality-inverted-elements" || { echo "FAIL quality-inverted-elements"; fails=$((fails + 1)); }

# Outputs that are not regular files are written in place: standard output,
# a named pipe (stays a pipe), a symbolic link (stays a link, its target written).
check stdout-output 0 "$DMO" convert "$H" - --output-format off
head -1 "$T/out.txt" | grep -q OFF || { echo "FAIL stdout-output: no mesh on standard output"; fails=$((fails + 1)); }
check_error stdout-needs-format 2 "standard output (-) has no extension: name the format with --output-format" "$DMO" convert "$H" -
mkfifo "$T/pipe"
cat "$T/pipe" >"$T/from_pipe.off" &
reader=$!
check pipe-output 0 "$DMO" optimize "$H" -o "$T/pipe" --output-format off -q
wait "$reader"
[ -p "$T/pipe" ] && [ -s "$T/from_pipe.off" ] && echo "ok   pipe-kept" || { echo "FAIL pipe-output: pipe replaced or empty"; fails=$((fails + 1)); }
ln -s "$T/link_target.off" "$T/link.off"
check symlink-output 0 "$DMO" convert "$H" "$T/link.off"
[ -L "$T/link.off" ] && [ -s "$T/link_target.off" ] && echo "ok   symlink-kept" || { echo "FAIL symlink-output"; fails=$((fails + 1)); }

# Every malformed input: exit 3, no output, no crash, and the message of
# tests/cli/bad_input_messages.txt: the file (TetGen: the .node or .ele part),
# where in it and what is wrong.
MESSAGES="$ROOT/tests/cli/bad_input_messages.txt"
for bad in "$ROOT"/tests/data/bad/*; do
    name=$(basename "$bad")
    case "$name" in *.ele) continue ;; esac
    want=$(awk -F '\t' -v n="$name" '$1 == n { print $2 }' "$MESSAGES")
    if [ -z "$want" ]; then
        echo "FAIL bad-input $name: no expected message in $MESSAGES"; fails=$((fails + 1)); continue
    fi
    timeout 20 "$DMO" convert "$bad" "$T/bad_out.vtk" >/dev/null 2>"$T/err.txt"
    rc=$?
    if [ "$rc" -ne 3 ] || [ -e "$T/bad_out.vtk" ] || ! grep -qF -- "$ROOT/tests/data/bad/$want" "$T/err.txt"; then
        echo "FAIL bad-input $name: exit $rc, expected 3 and the message '$want'"; cat "$T/err.txt"
        fails=$((fails + 1)); rm -f "$T/bad_out.vtk"
    fi
done
echo "bad-input corpus checked"

# A mixed volume mesh (tets, prisms, pyramids): measured and optimised as one
# problem, reported per kind, the same for 1 and 2 threads, connectivity kept.
MIXED="$ROOT/tests/data/prism_layer_small.msh"
check mixed-quality 0 "$DMO" quality "$MIXED" --json --worst 3
python3 -c "
import json, sys
r = json.load(open(sys.argv[1]))
assert r['element_counts'] == {'tetrahedron': 370, 'prism': 52, 'pyramid': 24}, r['element_counts']
assert set(r['per_kind']) == {'tetrahedron', 'prism', 'pyramid'}
assert 0 < r['dihedral_angles_deg']['min'] < r['dihedral_angles_deg']['max'] < 180
assert r['worst'][0]['kind'] in r['per_kind'] and r['worst'][0]['id'] > 0 and 'tag' in r['worst'][0]
" "$T/out.txt" || { echo "FAIL mixed-quality report"; fails=$((fails + 1)); }
check mixed-optimize-1 0 "$DMO" optimize "$MIXED" -o "$T/mixed1.msh" --threads 1 --report "$T/mixed.json"
check mixed-optimize-2 0 "$DMO" optimize "$MIXED" -o "$T/mixed2.msh" --threads 2
cmp -s "$T/mixed1.msh" "$T/mixed2.msh" || { echo "FAIL mixed: 1 and 2 threads differ"; fails=$((fails + 1)); }
python3 -c "
import json, sys
r = json.load(open(sys.argv[1]))
assert r['element_type'] == 'tetrahedron+prism+pyramid', r['element_type']
assert r['after']['min'] > r['before']['min'] and r['after']['inverted'] == 0
for kind, k in r['per_kind'].items():
    assert k['after']['min'] >= r['before']['min'], kind
" "$T/mixed.json" || { echo "FAIL mixed-optimize report"; fails=$((fails + 1)); }
# The element blocks (kinds, tags, connectivity) are written back as read (but for Gmsh's trailing blanks).
diff -w <(sed -n '/^\$Elements/,/^\$EndElements/p' "$MIXED") <(sed -n '/^\$Elements/,/^\$EndElements/p' "$T/mixed1.msh") >/dev/null \
    || { echo "FAIL mixed: elements changed"; fails=$((fails + 1)); }
check mixed-convert-vtu 0 "$DMO" convert "$MIXED" "$T/mixed.vtu"
check mixed-quality-vtu 0 "$DMO" quality "$T/mixed.vtu" --json
python3 -c "
import json, sys
a = json.load(open(sys.argv[1]))
assert a['per_kind']['prism']['min'] > 0 and a['element_counts']['prism'] == 52, a['per_kind']
" "$T/out.txt" || { echo "FAIL mixed: VTU copy measures differently"; fails=$((fails + 1)); }

echo "$fails failure(s)"
[ "$fails" -eq 0 ]
