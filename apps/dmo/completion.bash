# bash completion for dmo: subcommands, their options, option values and file
# names. Installed as share/bash-completion/completions/dmo.

_dmo_files() {
    compopt -o filenames 2>/dev/null
    mapfile -t COMPREPLY < <(compgen -f -- "$1")
}

_dmo() {
    local cur=${COMP_WORDS[COMP_CWORD]} prev="" sub="" i
    ((COMP_CWORD > 0)) && prev=${COMP_WORDS[COMP_CWORD - 1]}
    # --option=value: bash splits the word at '='.
    if [[ $cur == "=" ]]; then
        cur=""
    elif [[ $prev == "=" ]] && ((COMP_CWORD > 1)); then
        prev=${COMP_WORDS[COMP_CWORD - 2]}
    fi
    for ((i = 1; i < COMP_CWORD; i++)); do
        case ${COMP_WORDS[i]} in
            optimize | quality | convert) sub=${COMP_WORDS[i]} && break ;;
        esac
    done

    local formats="auto off obj ply stl mesh medit msh gmsh jigsaw vtk vtu node tetgen"
    case $prev in
        --boundary) mapfile -t COMPREPLY < <(compgen -W "slide fixed" -- "$cur"); return ;;
        --metric)
            mapfile -t COMPREPLY < <(compgen -W "mean_ratio min_angle radius_ratio condition scaled_jacobian" -- "$cur")
            return ;;
        --format) mapfile -t COMPREPLY < <(compgen -W "$formats" -- "$cur"); return ;;
        --output-format) mapfile -t COMPREPLY < <(compgen -W "${formats/ jigsaw/}" -- "$cur"); return ;;
        --msh-version) mapfile -t COMPREPLY < <(compgen -W "2.2 4.1" -- "$cur"); return ;;
        --surface)
            compopt -o nospace 2>/dev/null
            mapfile -t COMPREPLY < <(compgen -W "plane: sphere: cylinder:" -- "$cur")
            return ;;
        -o | --output | --report | --plot) _dmo_files "$cur"; return ;;
        --iterations | --grid | --depth | --tolerance | --stall-sweeps | --min-improvement | --focus | \
            --max-recenters | --feature-angle | --surface-tolerance | --surface-tolerance-diagonal | \
            --boundary-tolerance | --boundary-tolerance-diagonal | --min-feature-edges | --threads | \
            --histogram | --worst)
            COMPREPLY=(); return ;;  # a number
    esac

    local output="--output-format --msh-version --binary" opts
    case $sub in
        optimize)
            opts="-o --output --boundary --metric --iterations --grid --depth --tolerance --stall-sweeps
                  --min-improvement --focus --max-recenters --feature-angle --surface --surface-tolerance
                  --surface-tolerance-diagonal --boundary-offset --hausdorff --polish --boundary-tolerance
                  --boundary-tolerance-diagonal --min-feature-edges --threads --format $output --report
                  --histogram --plot -q --quiet -h --help" ;;
        quality) opts="--metric --json --histogram --worst --plot --format -h --help" ;;
        convert) opts="--format $output -h --help" ;;
        *)
            mapfile -t COMPREPLY < <(compgen -W "optimize quality convert --version -h --help" -- "$cur")
            return ;;
    esac
    if [[ $cur == -* ]]; then
        mapfile -t COMPREPLY < <(compgen -W "$opts" -- "$cur")
    else
        _dmo_files "$cur"
    fi
}

complete -F _dmo dmo
