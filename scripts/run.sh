#!/usr/bin/env bash
# The main job: install what is missing, build Release, then start the GUI on the demo
# project when a display is available, or else export the demo shot in batch and say
# where the frames went.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ug_install_packages
ug_build
cli="$UG_BUILD/app/underglass-cli"
demo_dir="${UG_DEMO_DIR:-$UG_ROOT/out/demo}"
mkdir -p "$demo_dir"
demo="$demo_dir/demo.ugproj"
if [ -f "$UG_ROOT/resources/demo/demo.ugsession" ] && "$cli" replay --help >/dev/null 2>&1; then
    if [ ! -f "$demo" ]; then
        say "building the demo project from resources/demo/demo.ugsession"
        "$cli" replay "$UG_ROOT/resources/demo/demo.ugsession" --out "$demo"
    fi
else
    if [ ! -f "$demo" ]; then
        say "creating a demo project (filled canvas) at $demo"
        "$cli" new "$demo" --size 512x512 --mm 160x160 --frames 24 --layers 2 --fill
    fi
fi
# Whether the display answers: a stale DISPLAY (no X server) would make the GUI abort.
display_answers() {
    [ -n "${WAYLAND_DISPLAY:-}" ] && return 0
    [ -n "${DISPLAY:-}" ] || return 1
    if command -v xset >/dev/null 2>&1; then
        timeout 5 xset q >/dev/null 2>&1
        return
    fi
    # No xset: look for the server's socket (':N' -> /tmp/.X11-unix/XN, 'host:N' -> TCP 6000+N).
    local host=${DISPLAY%:*} num=${DISPLAY##*:}
    num=${num%%.*}
    [[ "$num" =~ ^[0-9]+$ ]] || return 1
    if [ -z "$host" ] || [ "$host" = unix ]; then
        [ -S "/tmp/.X11-unix/X$num" ]
    else
        timeout 3 bash -c "exec 3<>/dev/tcp/$host/$((6000 + num))" 2>/dev/null
    fi
}
if [ -x "$UG_BUILD/app/underglass" ] && display_answers; then
    say "starting Underglass on $demo"
    exec "$UG_BUILD/app/underglass" "$demo"
fi
if "$cli" export --help >/dev/null 2>&1; then
    [ -n "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ] && say "DISPLAY=$DISPLAY does not answer (no X server there)"
    say "no display: exporting the demo shot in batch"
    "$cli" export "$demo" --format exr --out "$demo_dir/frames/demo_####.exr" --force # ours, from the last run
    say "frames written to $demo_dir/frames/"
else
    say "no display: project summary of $demo"
    "$cli" info "$demo"
fi
