#!/bin/bash
#
# underglass-slurm-export.sh — export an Underglass shot on a Slurm cluster as an array job.
#
# Usage:
#   sbatch --array=0-(N-1) underglass-slurm-export.sh [OPTIONS] PROJECT OUT_PATTERN FORMAT [EXPORT ARGS...]
#
#   PROJECT      the .ugproj file (on storage every node can read)
#   OUT_PATTERN  --out of `underglass-cli export`, e.g. /show/sq010/out/sh020_####.exr
#                (with --resimulate and a scene of several shots it must contain {shot})
#   FORMAT       exr | tiff | png | dpx
#   EXPORT ARGS  passed to `underglass-cli export` unchanged (--colorspace NAME, --scale K,
#                --aovs, --alpha, --bits N, ...). Do not pass --frames, --shot or --all-shots:
#                this script sets them.
#
# Options (each also read from the environment variable in brackets; the option wins):
#   --frames A-B    [UG_FRAMES]      total timeline range to export; default: the whole
#                                    timeline of the shot (`underglass-cli info --json`,
#                                    "timeline_frames"), 1..N
#   --chunks N      [UG_CHUNKS]      number of chunks. Without it: the array's task count, and
#                                    a task's chunk is its place in the array. With it, the
#                                    array ids are the chunk numbers 0..N-1, so some chunks
#                                    can be (re-)run alone: --array=3,7 --chunks 10.
#   --scene S       [UG_SCENE]       scene by number or name (default 1)
#   --shot SH       [UG_SHOT]        shot by number or name (default 1; not with --resimulate)
#   --resimulate    [UG_RESIMULATE=1] re-simulate from recorded input. A re-simulation runs a
#                                    shot from its first frame, so this mode splits by shot:
#                                    array task i exports shot i+1 of the scene, whole.
#   --cli PATH      [UG_CLI]         the underglass-cli to run (default: underglass-cli on PATH)
#   --task I        [UG_TASK]        run chunk I (0-based) by hand, outside Slurm, with --chunks
#   --dry-run       [UG_DRY_RUN=1]   print the command instead of running it
#
# Each array task takes a contiguous, balanced part of the range: with n frames and k chunks,
# chunk i is A + floor(i*n/k) .. A + floor((i+1)*n/k) - 1. Without --chunks a task's chunk is
# its place in the array, (SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN) / SLURM_ARRAY_TASK_STEP
# of SLURM_ARRAY_TASK_COUNT, so --array=1-4 or --array=0-6:2 work as well as --array=0-3.
# A task whose chunk is empty (more tasks than frames, or than shots) says so and exits 0.
#
# Examples:
#   sbatch --array=0-9 underglass-slurm-export.sh shot.ugproj 'out/sh_####.exr' exr --aovs
#   UG_FRAMES=101-340 sbatch --array=0-23 underglass-slurm-export.sh --shot 3 p.ugproj 'o/f_####.png' png
#   sbatch --array=0-4 underglass-slurm-export.sh --resimulate --scene 2 p.ugproj 'o/{shot}/f_####.exr' exr
#   # no Slurm: run chunk 2 of 4 here
#   underglass-slurm-export.sh --task 2 --chunks 4 p.ugproj 'o/f_####.exr' exr
#
# Export is deterministic (same project and options give the same bytes), so chunks exported on
# different nodes match a local export byte for byte, and failed chunks can simply be run again:
#   sbatch --array=3,7 underglass-slurm-export.sh --chunks 10 <the same arguments>
#
# Exit status: underglass-cli's (0 ok, 1 the export failed, 2 bad usage); this script's own
# errors: 2 bad usage or an array that does not fit, 1 when the project cannot be read.
# Progress and errors go to stderr, i.e. to the task's --error/--output log.
#
#SBATCH --job-name=underglass-export
#SBATCH --output=underglass-export-%A_%a.log
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=2
#SBATCH --mem=4G
#SBATCH --time=02:00:00
#SBATCH --requeue

# shellcheck disable=SC2015  # "A && B || die" is meant: die unless both hold
set -u
set -o pipefail

me=underglass-slurm-export
die() { # die STATUS MESSAGE
    echo "$me: error: $2" >&2
    exit "$1"
}
say() { echo "$me: $*" >&2; }

frames=${UG_FRAMES:-}
chunks=${UG_CHUNKS:-}
scene=${UG_SCENE:-1}
shot=${UG_SHOT:-}
resimulate=${UG_RESIMULATE:-0}
cli=${UG_CLI:-underglass-cli}
task=${UG_TASK:-}
dry_run=${UG_DRY_RUN:-0}

need_value() { [ $# -ge 2 ] && [ -n "$2" ] || die 2 "$1 needs a value"; }
while [ $# -gt 0 ]; do
    case "$1" in
    --frames) need_value "$@"; frames=$2; shift 2 ;;
    --frames=*) frames=${1#*=}; shift ;;
    --chunks) need_value "$@"; chunks=$2; shift 2 ;;
    --chunks=*) chunks=${1#*=}; shift ;;
    --scene) need_value "$@"; scene=$2; shift 2 ;;
    --scene=*) scene=${1#*=}; shift ;;
    --shot) need_value "$@"; shot=$2; shift 2 ;;
    --shot=*) shot=${1#*=}; shift ;;
    --resimulate) resimulate=1; shift ;;
    --cli) need_value "$@"; cli=$2; shift 2 ;;
    --cli=*) cli=${1#*=}; shift ;;
    --task) need_value "$@"; task=$2; shift 2 ;;
    --task=*) task=${1#*=}; shift ;;
    --dry-run) dry_run=1; shift ;;
    -h | --help)
        sed -n '3,/^#SBATCH/{/^#SBATCH/d;s/^# \{0,1\}//;p}' "$0"
        exit 0
        ;;
    --) shift; break ;;
    -*) die 2 "unknown option '$1' before PROJECT (see --help)" ;;
    *) break ;;
    esac
done

[ $# -ge 3 ] || die 2 "expected PROJECT OUT_PATTERN FORMAT [export args...] (see --help)"
project=$1 pattern=$2 format=$3
shift 3
for a in "$@"; do
    case "$a" in
    --frames | --frames=* | --shot | --shot=* | --all-shots | --scene | --scene=* | --out | --out=* | --format | --format=*)
        die 2 "'$a' is set by this script; use its own options (see --help)" ;;
    --resimulate) die 2 "put --resimulate before PROJECT: it changes how the job is split" ;;
    esac
done

is_uint() { [[ $1 =~ ^[0-9]+$ ]]; }
case "$resimulate" in 0 | 1) ;; *) die 2 "UG_RESIMULATE must be 0 or 1, not '$resimulate'" ;; esac
[ "$resimulate" = 1 ] && [ -n "$shot" ] && die 2 "--resimulate splits by shot; do not give --shot"
[ "$resimulate" = 1 ] && [ -n "$frames" ] && die 2 "--resimulate splits by shot; do not give --frames"

# Which task of how many.
if [ -n "$task" ]; then
    is_uint "$task" || die 2 "--task '$task' is not a number"
    [ -n "$chunks" ] || die 2 "--task needs --chunks"
    index=$task
    count=$chunks
elif [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then
    is_uint "$SLURM_ARRAY_TASK_ID" || die 2 "unexpected SLURM_ARRAY_TASK_ID '$SLURM_ARRAY_TASK_ID'"
    if [ -n "$chunks" ]; then
        # The array ids are chunk numbers: any subset of 0..chunks-1 (a re-run of some chunks).
        is_uint "$chunks" && [ "$chunks" -ge 1 ] || die 2 "--chunks '$chunks' is not a positive number"
        [ "$SLURM_ARRAY_TASK_ID" -lt "$chunks" ] ||
            die 2 "array task $SLURM_ARRAY_TASK_ID is not a chunk of --chunks $chunks (ids are 0..$((chunks - 1)))"
        index=$SLURM_ARRAY_TASK_ID
        count=$chunks
    else
        # A regular array (--array=0-9, 1-10, 0-18:2): chunk = place in the array.
        tmin=${SLURM_ARRAY_TASK_MIN:-0}
        tstep=${SLURM_ARRAY_TASK_STEP:-1}
        is_uint "$tmin" && is_uint "$tstep" && [ "$tstep" -ge 1 ] ||
            die 2 "unexpected SLURM_ARRAY_TASK_MIN/STEP ('$tmin', '$tstep'); give --chunks N with ids 0..N-1"
        if [ -n "${SLURM_ARRAY_TASK_COUNT:-}" ]; then
            count=$SLURM_ARRAY_TASK_COUNT
        else
            count=$(((${SLURM_ARRAY_TASK_MAX:-$SLURM_ARRAY_TASK_ID} - tmin) / tstep + 1))
        fi
        index=$(((SLURM_ARRAY_TASK_ID - tmin) / tstep))
        if [ $(((SLURM_ARRAY_TASK_ID - tmin) % tstep)) -ne 0 ] || [ "$index" -ge "$count" ]; then
            die 2 "array task $SLURM_ARRAY_TASK_ID: the array is not a regular range; give --chunks N and ids 0..N-1"
        fi
    fi
else
    die 2 "not an array task (no SLURM_ARRAY_TASK_ID): submit with sbatch --array=0-N, or run one chunk with --task I --chunks N"
fi
is_uint "$count" && [ "$count" -ge 1 ] || die 2 "chunk count '$count' is not a positive number"
[ "$index" -lt "$count" ] || die 2 "task $index is outside $count chunks"

command -v "$cli" >/dev/null 2>&1 || die 1 "underglass-cli not found ('$cli'); put it on PATH or set UG_CLI / --cli"
[ -r "$project" ] || die 1 "$project: cannot read the project (is it on storage this node can see?)"

# Describe the project (only when the range or the shot count is needed): the number of shots
# of a scene, or the timeline range 1-N of a shot, from `underglass-cli info --json`.
info_py='import json, sys
j = json.load(sys.stdin)
def pick(items, key, what):
    if key.isdigit():  # like underglass-cli: a number is a 1-based index, else a name
        if 1 <= int(key) <= len(items):
            return items[int(key) - 1]
    else:
        for it in items:
            if it["name"] == key:
                return it
    sys.exit("no %s \"%s\" (there are %d)" % (what, key, len(items)))
sc = pick(j["scenes"], sys.argv[2], "scene")
if sys.argv[1] == "shots":
    print(len(sc["shots"]))
else:
    sh = pick(sc["shots"], sys.argv[3], "shot")
    if "timeline_frames" not in sh:
        sys.exit("this underglass-cli has no timeline_frames in info --json; give --frames A-B")
    print("1-%d" % sh["timeline_frames"])'
info_value() { # info_value shots SCENE | info_value range SCENE SHOT
    local json msg
    command -v python3 >/dev/null 2>&1 || die 1 "python3 is needed to read 'underglass-cli info --json' (or give --frames A-B)"
    json=$("$cli" info "$project" --json) || die 1 "$project: 'underglass-cli info --json' failed (see above)"
    msg=$(python3 -c "$info_py" "$@" <<<"$json" 2>&1) || die 1 "$project: $msg"
    echo "$msg"
}

if [ "$resimulate" = 1 ]; then
    nshots=$(info_value shots "$scene") || exit
    is_uint "$nshots" || die 1 "$project: unexpected shot count '$nshots'"
    [ "$count" -ge "$nshots" ] ||
        die 2 "scene '$scene' has $nshots shots but the array has $count tasks; --resimulate needs one task per shot (--array=0-$((nshots - 1)))"
    if [ "$index" -ge "$nshots" ]; then
        say "task $index: scene '$scene' has only $nshots shots; nothing to do"
        exit 0
    fi
    if [ "$nshots" -gt 1 ] && [[ $pattern != *"{shot}"* ]]; then
        die 2 "OUT_PATTERN '$pattern' has no {shot}: the scene's $nshots shots would overwrite each other"
    fi
    # --force: a task owns its shot's frames, and a task run again (a failed or preempted
    # one) writes the same bytes over what it left.
    cmd=("$cli" export "$project" --scene "$scene" --shot "$((index + 1))" --resimulate --force
        --format "$format" --out "$pattern" "$@")
    say "task $index of $count: re-simulating scene $scene shot $((index + 1)) of $nshots"
else
    if [ -z "$frames" ]; then
        frames=$(info_value range "$scene" "${shot:-1}") || exit
    fi
    [[ $frames =~ ^([0-9]+)(-([0-9]+))?$ ]] || die 2 "--frames '$frames' is not A-B or A"
    first=$((10#${BASH_REMATCH[1]}))
    last=$((10#${BASH_REMATCH[3]:-${BASH_REMATCH[1]}}))
    [ "$first" -ge 1 ] && [ "$last" -ge "$first" ] || die 2 "--frames $frames is empty or starts before frame 1"
    n=$((last - first + 1))
    a=$((first + index * n / count))
    b=$((first + (index + 1) * n / count - 1))
    if [ "$b" -lt "$a" ]; then
        say "task $index of $count: no frames (only $n frames in $frames); nothing to do"
        exit 0
    fi
    # --force: a task owns its chunk's frames (see the resimulate case above).
    cmd=("$cli" export "$project" --scene "$scene" --frames "$a-$b" --format "$format" --out "$pattern" --force)
    [ -n "$shot" ] && cmd+=(--shot "$shot")
    cmd+=("$@")
    say "task $index of $count: frames $a-$b of $frames"
fi

if [ "$dry_run" = 1 ]; then
    printf '%q ' "${cmd[@]}"
    echo
    exit 0
fi
# exec: underglass-cli's exit status is the task's, and SIGTERM from scancel/timeouts reaches
# it directly (it stops cleanly without half-written frames).
exec "${cmd[@]}"
