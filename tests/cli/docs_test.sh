#!/usr/bin/env bash
# The man page (docs/dmo.1) and the bash completion (apps/dmo/completion.bash)
# against the CLI itself: every subcommand and option that `dmo ... --help`
# lists is documented and completed, neither names one the CLI lacks, the man
# page has the tool's version, and option values and file names complete.
set -u
DMO="$1"
ROOT="$2"
MAN="$ROOT/docs/dmo.1"
# shellcheck source=../../apps/dmo/completion.bash
source "$ROOT/apps/dmo/completion.bash"
T="$(mktemp -d)"
trap 'rm -rf "$T"' EXIT
fails=0
bad() { echo "FAIL $*"; fails=$((fails + 1)); }
expect() {  # expect NAME WANTED GOT
    if [ "$2" = "$3" ]; then echo "ok   $1"; else bad "$1: got '$3', expected '$2'"; fi
}
completions() {  # completions WORD...: what completing the last word offers, one line
    COMP_WORDS=("$@")
    COMP_CWORD=$(($# - 1))
    COMPREPLY=()
    _dmo
    echo "${COMPREPLY[*]}"
}
options_of() {  # the options `dmo [SUBCOMMAND] --help` lists, one a line
    "$DMO" "$@" --help | awk '/^  -/ { n = split($1, names, ","); for (i = 1; i <= n; i++) print names[i] }'
}

subcommands="$("$DMO" --help | awk '/^Subcommands:/ { on = 1; next } on && NF == 0 { on = 0 } on { print $1 }')"
[ -n "$subcommands" ] || bad "dmo --help lists no subcommands"
all_options="$(options_of)"
top_offered=" $(completions dmo "") "
for opt in $(options_of); do
    [[ $top_offered == *" $opt "* ]] || bad "completion: dmo $opt not offered"
done
for sub in $subcommands; do
    grep -qx "\.B dmo $sub" "$MAN" || bad "man page: dmo $sub not in the synopsis"
    grep -qx "\.B $sub" "$MAN" || bad "man page: no entry for dmo $sub"
    [[ $top_offered == *" $sub "* ]] || bad "completion: subcommand $sub not offered"
    listed="$(options_of "$sub")"
    all_options+=$'\n'"$listed"
    offered="$(completions dmo "$sub" -)"
    for opt in $listed; do
        grep -qF -- "${opt//-/\\-}" "$MAN" || bad "man page: dmo $sub $opt not documented"
        [[ " $offered " == *" $opt "* ]] || bad "completion: dmo $sub $opt not offered"
    done
    for opt in $offered; do
        grep -qx -- "$opt" <<<"$listed" || bad "completion: dmo $sub $opt is no option of the CLI"
    done
done
for opt in $(grep -o -- '\\-\\-[a-z]\(\\-\|[a-z]\)*' "$MAN" | sed 's/\\-/-/g' | sort -u); do
    grep -qx -- "$opt" <<<"$all_options" || bad "man page: $opt is no option of the CLI"
done
echo "ok   man page and completion list the CLI's subcommands and options"

version="$("$DMO" --version)"
grep -q "^\.TH DMO 1 .*\"$version\"" "$MAN" || bad "man page: .TH does not name '$version'"
if command -v groff >/dev/null; then
    warnings="$(groff -man -ww -z "$MAN" 2>&1)"
    expect "man page: groff warnings" "" "$warnings"
fi

expect "complete a subcommand" "optimize" "$(completions dmo op)"
expect "complete an option" "--boundary --boundary-offset --boundary-tolerance --boundary-tolerance-diagonal" \
    "$(completions dmo optimize --bou)"
expect "complete --metric values" "mean_ratio min_angle" "$(completions dmo optimize --metric m)"
expect "complete --metric=value" "mean_ratio min_angle" "$(completions dmo optimize --metric = m)"
expect "complete --boundary values" "slide fixed" "$(completions dmo optimize in.off --boundary "")"
expect "no read-only output format" "" "$(completions dmo convert a.msh b.off --output-format j)"
expect "input formats" "jigsaw" "$(completions dmo convert a.msh b.off --format j)"
expect "numbers are not completed" "" "$(completions dmo optimize --grid "")"
mkdir "$T/dir" && touch "$T/dir/mesh one.off" "$T/dir/mesh2.msh" "$T/dir/other.vtu"
(
    cd "$T/dir" || exit 1
    completions dmo quality me >/dev/null
    printf '%s\n' "${COMPREPLY[@]}" | sort >"$T/files"
    completions dmo optimize in.off -o o >"$T/output"
)
expect "complete input file names" $'mesh one.off\nmesh2.msh' "$(cat "$T/files")"
expect "complete the output file name" "other.vtu" "$(cat "$T/output")"

[ "$fails" -eq 0 ] || { echo "$fails failed"; exit 1; }
