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
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -x "$UG_BUILD/app/underglass" ]; then
    say "starting Underglass on $demo"
    exec "$UG_BUILD/app/underglass" "$demo"
fi
if "$cli" export --help >/dev/null 2>&1; then
    say "no display: exporting the demo shot in batch"
    "$cli" export "$demo" --format exr --out "$demo_dir/frames/demo_####.exr"
    say "frames written to $demo_dir/frames/"
else
    say "no display: project summary of $demo"
    "$cli" info "$demo"
fi
