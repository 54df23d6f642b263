# bench/common.sh: shared by the bench scripts; source it from the repository root.
# Defines die/note (prefixed with the script's name), checks the working directory,
# parses the common options into THREADS, OUTDIR, DMO_BIN and LIST (the other words),
# and finds the dmo executable. A script with options of its own defines
# extra_option WORD (returns 0 when it took the word).
SCRIPT_NAME=$(basename "$0")
die() { echo "$SCRIPT_NAME: $*" >&2; exit 1; }
note() { echo "$SCRIPT_NAME: $*" >&2; }
[ -f CMakeLists.txt ] && [ -d include/dmo ] || die "run me from the dmo repository root"
SHARED=../shared           # meshes and peers, beside the repository
MESHES="$SHARED/meshes"
PEERS="$SHARED/peers"
PY=/usr/bin/python3        # the peers' checkers use Debian's numpy/scipy
# Defaults of the common options (a script may change them before parse_common_args).
THREADS=""
DMO_BIN=""
LIST=()

# parse_common_args HELP_RANGE "$@": HELP_RANGE is the sed range of the script's usage header.
parse_common_args() {
  local help="$1"
  shift
  while [ $# -gt 0 ]; do
    case "$1" in
      --threads) [ $# -ge 2 ] || die "--threads needs a value"; THREADS="$2"; shift ;;
      --out) [ $# -ge 2 ] || die "--out needs a value"; OUTDIR="$2"; shift ;;
      --dmo) [ $# -ge 2 ] || die "--dmo needs a value"; DMO_BIN="$2"; shift ;;
      -h|--help) sed -n "$help" "$0"; exit 0 ;;
      -*) if declare -F extra_option >/dev/null && extra_option "$1"; then :; else die "unknown option $1 (see --help)"; fi ;;
      *) LIST+=("$1") ;;
    esac
    shift
  done
}

# split_runs_option "$@": RUNS from `--runs N` (default 3), the other words into
# ARGS (for parse_common_args); for the scripts that report the best of N runs.
split_runs_option() {
  RUNS=3
  ARGS=()
  while [ $# -gt 0 ]; do
    if [ "$1" = "--runs" ]; then
      [ $# -ge 2 ] || die "--runs needs a value"
      RUNS="$2"
      shift 2
      continue
    fi
    ARGS+=("$1")
    shift
  done
}

# find_dmo: DMO_BIN, else $DMO, else the first built one.
find_dmo() {
  DMO_BIN="${DMO_BIN:-${DMO:-}}"
  if [ -z "$DMO_BIN" ]; then
    for c in build/release/apps/dmo build/bench/apps/dmo build/ci/apps/dmo build/debug/apps/dmo; do
      if [ -x "$c" ]; then DMO_BIN="$c"; break; fi
    done
  fi
  [ -n "$DMO_BIN" ] && [ -x "$DMO_BIN" ] ||
    die "no dmo executable: build one (cmake --preset release && cmake --build --preset release -j2) or pass --dmo PATH"
}
