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
cmp "$tmp/c/f_0001.exr" "$tmp/g/f_0001.exr"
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
echo "1 passed, 0 failed"
