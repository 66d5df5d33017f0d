# bash completion for rotconv                                  -*- shell-script -*-
#
# Install as /usr/share/bash-completion/completions/rotconv (or source it from ~/.bashrc).
# Works with bash-completion (it uses _init_completion and _filedir when they are defined)
# and without it (it then reads the command line from COMP_LINE and COMP_POINT).
#
# tests/docs checks that the options here are those of `rotconv ... --help` and that the forms
# are those of core::form_spellings() (src/core/form.cpp).

_rotconv_forms="quat quat:wxyz quat:xyzw rpy ypr euler:unity euler:unreal axisangle rotvec mrp gibbs
matrix matrix:row matrix:col matrix4 matrix4:row matrix4:col
euler:XYZ euler:xyz euler:XZY euler:xzy euler:YXZ euler:yxz euler:YZX euler:yzx
euler:ZXY euler:zxy euler:ZYX euler:zyx euler:XYX euler:xyx euler:XZX euler:xzx
euler:YXY euler:yxy euler:YZY euler:yzy euler:ZXZ euler:zxz euler:ZYZ euler:zyz
euler:rxyz euler:sxyz euler:rxzy euler:sxzy euler:ryxz euler:syxz euler:ryzx euler:syzx
euler:rzxy euler:szxy euler:rzyx euler:szyx euler:rxyx euler:sxyx euler:rxzx euler:sxzx
euler:ryxy euler:syxy euler:ryzy euler:syzy euler:rzxz euler:szxz euler:rzyz euler:szyz"

# The pseudo-forms that -t takes besides the forms: angle (every command), vector (apply), the
# rates (interp and resample).
_rotconv_to_extra="angle"
_rotconv_apply_to_extra="vector"
_rotconv_sequence_to_extra="angvel angvel:body angacc angacc:body"

# The commands (rotconv --list-commands).
_rotconv_commands="convert interp resample compose inverse apply diff mean align random"

# The named frames of --in-frame and --out-frame (src/core/frame.hpp), then the systems' pairs
# (ros = enu/flu, px4 = ned/frd); three letters work too.
_rotconv_frames="flu enu ned frd opencv opengl gltf unity unreal ros px4"

# Options of every command, then those of each.
_rotconv_common_options="-f --from -t --to -i --input --input-format --cols --delimiter --format --no-header --units
--in-units --out-units --in-frame --out-frame --precision --lossless --unwrap --no-unwrap -q --quiet --keep-going
--strict --tolerance --orthonormalize -h --help"
_rotconv_convert_options="-j --threads"
_rotconv_interp_options="--method --long-way --steps --at"
_rotconv_resample_options="--method --long-way --fps --dt --count --times --clamp --time-col --key-fps --start-frame --time-unit --max-samples"
_rotconv_compose_options="--left --right --running"
_rotconv_inverse_options=""
_rotconv_apply_options="--vector --direction"
_rotconv_diff_options="--consecutive"
_rotconv_mean_options="--weight-col"
_rotconv_align_options="--weight-col"
_rotconv_random_options="-n --count --seed"

# Removes from each COMPREPLY entry the part of the word that readline treats as a separate
# word (up to the last character of COMP_WORDBREAKS, such as ':' in euler:ZYX or '=' in
# --format=csv), since readline replaces only what follows it.
_rotconv_trim_wordbreaks()
{
    local word=$1 i prefix=""
    for ((i = ${#word} - 1; i >= 0; i--)); do
        if [[ ${COMP_WORDBREAKS-} == *"${word:i:1}"* ]]; then
            prefix=${word:0:i+1}
            break
        fi
    done
    [[ -n $prefix ]] || return 0
    for i in "${!COMPREPLY[@]}"; do
        COMPREPLY[i]=${COMPREPLY[i]#"$prefix"}
    done
}

_rotconv()
{
    local cur prev words cword
    if declare -F _init_completion >/dev/null 2>&1; then
        # ':' (euler:ZYX) and '=' (--format=csv) stay inside the word.
        _init_completion -n := || return
    else
        COMPREPLY=()
        if [[ -n ${COMP_LINE-} ]]; then
            local line=${COMP_LINE:0:${COMP_POINT:-${#COMP_LINE}}}
            read -r -a words <<<"$line"
            [[ -z $line || $line == *[[:space:]] ]] && words+=("")
            cword=$((${#words[@]} - 1))
        else
            words=("${COMP_WORDS[@]}")
            cword=$COMP_CWORD
        fi
        cur=${words[cword]-}
        prev=""
        ((cword > 0)) && prev=${words[cword - 1]}
    fi

    # After "--" every argument is a NUMBER.
    local i
    for ((i = 1; i < cword; i++)); do
        [[ ${words[i]} == -- ]] && return
    done

    # The command: the first argument if it names one, else convert (the default).
    local command=convert
    case ${words[1]-} in
        convert | interp | resample | compose | inverse | apply | diff | mean | align | random)
            ((cword > 1)) && command=${words[1]} ;;
    esac

    # --option=value: complete the value, keeping "--option=" in front.
    local value_prefix=""
    if [[ $cur == --*=* ]]; then
        prev=${cur%%=*}
        value_prefix=$prev=
        cur=${cur#*=}
    fi

    local word=$value_prefix$cur
    case $prev in
        -f | --from)
            mapfile -t COMPREPLY < <(compgen -W "$_rotconv_forms" -P "$value_prefix" -- "$cur")
            _rotconv_trim_wordbreaks "$word"
            return
            ;;
        -t | --to)
            # A comma-separated list: complete the last item, keeping the ones before it.
            local before=""
            [[ $cur == *,* ]] && before=${cur%,*},
            local to="$_rotconv_forms $_rotconv_to_extra"
            [[ $command == apply ]] && to+=" $_rotconv_apply_to_extra"
            [[ $command == interp || $command == resample ]] && to+=" $_rotconv_sequence_to_extra"
            mapfile -t COMPREPLY < <(compgen -W "$to" -P "$value_prefix$before" -- "${cur##*,}")
            _rotconv_trim_wordbreaks "$word"
            return
            ;;
        -i | --input)
            if [[ -z $value_prefix ]] && declare -F _filedir >/dev/null 2>&1; then
                _filedir
            else
                compopt -o filenames 2>/dev/null
                mapfile -t COMPREPLY < <(compgen -f -P "$value_prefix" -- "$cur")
                _rotconv_trim_wordbreaks "$word"
            fi
            return
            ;;
        --format)
            mapfile -t COMPREPLY < <(compgen -W "text pretty csv json jsonl" -P "$value_prefix" -- "$cur")
            _rotconv_trim_wordbreaks "$word"
            return
            ;;
        --input-format)
            mapfile -t COMPREPLY < <(compgen -W "auto text json" -P "$value_prefix" -- "$cur")
            _rotconv_trim_wordbreaks "$word"
            return
            ;;
        --delimiter)
            mapfile -t COMPREPLY < <(compgen -W "auto comma semicolon tab space any" -P "$value_prefix" -- "$cur")
            _rotconv_trim_wordbreaks "$word"
            return
            ;;
        --method)
            mapfile -t COMPREPLY < <(compgen -W "slerp nlerp squad bezier cubic cubic:symmetric channels:linear channels:cubic" -P "$value_prefix" -- "$cur")
            _rotconv_trim_wordbreaks "$word"
            return
            ;;
        --in-frame | --out-frame)
            # FRAME or FRAME/BODY: complete the part after the slash, keeping the one before it.
            local world=""
            [[ $cur == */* ]] && world=${cur%%/*}/
            mapfile -t COMPREPLY < <(compgen -W "$_rotconv_frames" -P "$value_prefix$world" -- "${cur#*/}")
            _rotconv_trim_wordbreaks "$word"
            return
            ;;
        --time-unit)
            mapfile -t COMPREPLY < <(compgen -W "s ms us ns" -P "$value_prefix" -- "$cur")
            _rotconv_trim_wordbreaks "$word"
            return
            ;;
        --units | --in-units | --out-units)
            mapfile -t COMPREPLY < <(compgen -W "deg rad" -P "$value_prefix" -- "$cur")
            _rotconv_trim_wordbreaks "$word"
            return
            ;;
        --cols | --precision | --tolerance | --steps | --at | --fps | --dt | --count | --times | --time-col | --key-fps | --start-frame | --max-samples | \
            --left | --right | --vector | --weight-col | -n | --seed | -j | --threads)
            # A number or a list: nothing to offer.
            return
            ;;
    esac
    [[ -n $value_prefix ]] && return

    if ((cword == 1)) && [[ $cur != -* ]]; then
        mapfile -t COMPREPLY < <(compgen -W "$_rotconv_commands" -- "$cur")
        return
    fi
    if [[ $cur == -* ]]; then
        local options=$_rotconv_common_options
        local own=_rotconv_${command}_options
        options+=" ${!own}"
        ((cword == 1)) && options+=" --version --list-forms --list-commands"
        mapfile -t COMPREPLY < <(compgen -W "$options" -- "$cur")
    fi
}
complete -F _rotconv rotconv

# ---- identify (begin) ------------------------------------------------------------------------
# identify takes a FAMILY (-f), the known FORM (-k) and options of its own: it is completed
# here, and everything else by _rotconv above (to which identify is added as a command).
_rotconv_identify_options="-f --from -k --known --frames --tolerance --orthonormalize --format --in-units -i --input
--cols --delimiter -q --quiet --keep-going -h --help"

_rotconv_with_identify()
{
    local line=${COMP_LINE:0:${COMP_POINT:-${#COMP_LINE}}} w
    read -r -a w <<<"$line"
    [[ -z $line || $line == *[[:space:]] ]] && w+=("")
    local n=$((${#w[@]} - 1))
    if [[ ${w[1]-} != identify ]] || ((n < 2)); then
        _rotconv "$@"
        # "rotconv <Tab>": identify is a command too.
        if ((n == 1)) && [[ ${w[1]-} != -* && identify == "${w[1]-}"* ]]; then COMPREPLY+=(identify); fi
        return
    fi
    local cur=${w[n]} prev=${w[n - 1]} value_prefix="" i
    for ((i = 2; i < n; i++)); do
        [[ ${w[i]} == -- ]] && return
    done
    if [[ $cur == --*=* ]]; then
        prev=${cur%%=*}
        value_prefix=$prev=
        cur=${cur#*=}
    fi
    local word=$value_prefix$cur values=""
    case $prev in
        -f | --from) values="euler quat axisangle rotvec matrix" ;;
        -k | --known) values=$_rotconv_forms ;;
        --format) values="text json" ;;
        --in-units) values="deg rad" ;;
        --delimiter) values="auto comma semicolon tab space any" ;;
        -i | --input)
            compopt -o filenames 2>/dev/null
            mapfile -t COMPREPLY < <(compgen -f -P "$value_prefix" -- "$cur")
            _rotconv_trim_wordbreaks "$word"
            return
            ;;
        --tolerance | --cols) return ;;
    esac
    if [[ -n $values ]]; then
        mapfile -t COMPREPLY < <(compgen -W "$values" -P "$value_prefix" -- "$cur")
        _rotconv_trim_wordbreaks "$word"
        return
    fi
    [[ -n $value_prefix ]] && return
    [[ $cur == -* ]] && mapfile -t COMPREPLY < <(compgen -W "$_rotconv_identify_options" -- "$cur")
}
complete -F _rotconv_with_identify rotconv
# ---- identify (end) --------------------------------------------------------------------------

# ex: filetype=sh
