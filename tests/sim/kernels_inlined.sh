#!/usr/bin/env bash
# Every kernel variant (sim/ops/KernelDispatch.h) runs its own instruction set: no
# ...Avx512/...Avx2/...Baseline function of ug::sim::ops calls or jumps into another function of
# ug::sim::ops (a helper of the kernel files, which must be inlined). Calls elsewhere, a
# TiledGrid lookup or memcpy, are fine. A helper that GCC did not inline stays baseline code
# that every variant calls, which no result shows: the variants compute bit-identical floats
# either way.
#   kernels_inlined.sh BINARY   (exit 77: this build has no kernel variants)
set -euo pipefail
bin=$1
command -v objdump >/dev/null || { echo "objdump (binutils) is missing"; exit 1; }
dis=$(mktemp)
trap 'rm -f "$dis"' EXIT
objdump -d --no-show-raw-insn -C "$bin" >"$dis"
variants=$(grep -cE '^[0-9a-f]+ <ug::sim::ops::[A-Za-z]+(Avx512|Avx2)\(' "$dis" || true)
if [ "$variants" -eq 0 ]; then
    echo "no kernel variants in $bin (not GCC >= 12 on x86-64): nothing to check"
    exit 77
fi
bad=$(awk '
    /^[0-9a-f]+ <.*>:$/ { fn = $0; sub(/^[0-9a-f]+ </, "", fn); sub(/>:$/, "", fn); inVariant = fn ~ /^ug::sim::ops::[A-Za-z]+(Avx512|Avx2|Baseline)\(/; next }
    inVariant && /\t(call|jmp) +[0-9a-f]+ </ {
        target = $0; match(target, /(call|jmp) +[0-9a-f]+ </); target = substr(target, RSTART + RLENGTH); sub(/>$/, "", target)
        if (target ~ /@plt$/) next
        base = target; sub(/\+0x[0-9a-f]+$/, "", base)
        if (base == fn || target !~ /ug::sim::ops::/) next
        print fn " -> " target
    }' "$dis" | sort -u)
if [ -n "$bad" ]; then
    echo "kernel variants call out-of-line helpers of ug::sim::ops (mark each UG_SIM_KERNEL_HELPER):"
    echo "$bad"
    exit 1
fi
echo "$variants kernel variants checked: none calls a helper out of line"
