#!/usr/bin/env bash
# `underglass-cli replay --backend gl` and `export --resimulate --backend gl` give the same
# paint as the CPU reference: the frames
# exported from both projects are equal byte for byte (llvmpipe; a GPU may differ within
# the conformance suite's tolerances, then this test states it).
set -euo pipefail
cli=$1 session=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$cli" replay "$session" --out "$tmp/cpu.ugproj" 2>"$tmp/cpu.log"
"$cli" replay "$session" --out "$tmp/gl.ugproj" --backend gl 2>"$tmp/gl.log"
grep -q "backend: gl" "$tmp/gl.log" || { echo "the GL replay did not run on GL:"; cat "$tmp/gl.log"; exit 1; }
grep -Eq "backend: cpu \((baseline|avx2|avx512)\)" "$tmp/cpu.log" || { echo "the CPU replay did not name its kernel variant:"; cat "$tmp/cpu.log"; exit 1; }
mkdir "$tmp/c" "$tmp/g"
"$cli" export "$tmp/cpu.ugproj" --format exr --float --aovs --out "$tmp/c/f_####.exr" 2>/dev/null
"$cli" export "$tmp/gl.ugproj" --format exr --float --aovs --out "$tmp/g/f_####.exr" 2>/dev/null
# Every frame, not just the first: the same set of files, equal byte for byte.
n=0
for f in "$tmp"/c/*.exr; do cmp "$f" "$tmp/g/$(basename "$f")"; n=$((n + 1)); done
[ "$n" -gt 0 ] || { echo "no exported frames"; exit 1; }
[ "$(ls "$tmp/g" | wc -l)" -eq "$n" ] || { echo "the GL project exports $(ls "$tmp/g" | wc -l) files, the CPU one $n"; exit 1; }
# export --resimulate --backend gl re-runs the shot on GL: the same frames as on the CPU.
mkdir "$tmp/rc" "$tmp/rg"
"$cli" export "$tmp/cpu.ugproj" --format exr --float --resimulate --out "$tmp/rc/f_####.exr" 2>/dev/null
"$cli" export "$tmp/cpu.ugproj" --format exr --float --resimulate --backend gl --out "$tmp/rg/f_####.exr" 2>/dev/null
for f in "$tmp"/rc/*.exr; do cmp "$f" "$tmp/rg/$(basename "$f")"; done
# --backend without --resimulate is a usage error (stored paint is not simulated).
set +e
"$cli" export "$tmp/cpu.ugproj" --format exr --backend gl --out "$tmp/x_####.exr" 2>"$tmp/err.log"; rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "resimulate" "$tmp/err.log" || { echo "export --backend without --resimulate: rc=$rc"; cat "$tmp/err.log"; exit 1; }
# An unknown backend is a usage error naming it.
set +e
"$cli" replay "$session" --out "$tmp/x.ugproj" --backend vulkan 2>"$tmp/err.log"; rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "unknown backend 'vulkan' (cpu, gl)" "$tmp/err.log" || { echo "bad --backend: rc=$rc"; cat "$tmp/err.log"; exit 1; }
# A stale DISPLAY (no X server there) is a clear failure naming it, not an abort in xcb.
set +e
env -u QT_QPA_PLATFORM -u WAYLAND_DISPLAY DISPLAY=:77 "$cli" replay "$session" --out "$tmp/d.ugproj" --backend gl \
    >"$tmp/dead.out" 2>"$tmp/dead.log"; rc=$?
set -e
[ "$rc" -eq 1 ] && grep -q "no X server answers on DISPLAY ':77'" "$tmp/dead.log" && [ ! -e "$tmp/d.ugproj" ] ||
    { echo "--backend gl with a dead DISPLAY: rc=$rc"; cat "$tmp/dead.log"; exit 1; }
# A Wayland display that is not there, or a Qt platform that does not exist, is the same clear
# failure (Qt ends the process when no platform starts: the CLI tries one in a child first).
for case in "WAYLAND_DISPLAY=wayland-77 DISPLAY=" "QT_QPA_PLATFORM=nonesuch"; do
    set +e
    env -u QT_QPA_PLATFORM -u WAYLAND_DISPLAY $case "$cli" replay "$session" --out "$tmp/p.ugproj" --backend gl \
        >"$tmp/plat.out" 2>"$tmp/plat.log"; rc=$?
    set -e
    [ "$rc" -eq 1 ] && grep -q "the GL backend needs a display, but no Qt platform starts with .*=" "$tmp/plat.log" &&
        [ ! -e "$tmp/p.ugproj" ] || { echo "--backend gl with $case: rc=$rc"; cat "$tmp/plat.log"; exit 1; }
done
# Without --backend gl the same stale DISPLAY does not matter (the CPU needs no display).
env -u QT_QPA_PLATFORM -u WAYLAND_DISPLAY DISPLAY=:77 "$cli" replay "$session" --out "$tmp/d.ugproj" 2>/dev/null
echo "1 passed, 0 failed"
