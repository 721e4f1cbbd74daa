#!/usr/bin/env bash
# Every kernel variant (sim/ops/KernelDispatch.h) runs its own instruction set: no
# ...Avx512/...Avx2/...Baseline function of ug::sim::ops, nor a kernel's dispatcher, calls or
# jumps into another function of ug::sim::ops (a helper of the kernel files, which must be
# inlined). Calls elsewhere, a TiledGrid lookup or memcpy, are fine. A helper that GCC did not
# inline stays baseline code that every variant calls, which no result shows: the variants
# compute bit-identical floats either way.
#   kernels_inlined.sh BINARY SOURCE_DIR   (exit 77: this build has no kernel variants)
# BINARY links every stage kernel; SOURCE_DIR is the project's, for the list of kernels (every
# UG_SIM_KERNEL in sim/ops), each of which must have its AVX-512 and AVX2 variants in BINARY.
set -euo pipefail
bin=$1 src=$2
command -v objdump >/dev/null || { echo "objdump (binutils) is missing"; exit 1; }
dis=$(mktemp)
trap 'rm -f "$dis"' EXIT
objdump -d --no-show-raw-insn -C "$bin" >"$dis"
kernels=$(grep -ho 'UG_SIM_KERNEL([A-Za-z0-9_:]*, *[A-Za-z0-9_]*' "$src"/sim/ops/*.cpp | sed 's/.*, *//' | sort -u)
[ -n "$kernels" ] || { echo "no UG_SIM_KERNEL found under $src/sim/ops"; exit 1; }
if ! grep -qE '^[0-9a-f]+ <ug::sim::ops::[A-Za-z0-9_]+(Avx512|Avx2)\(' "$dis"; then
    echo "no kernel variants in $bin (not GCC >= 12 on x86-64): nothing to check"
    exit 77
fi
missing=""
for k in $kernels; do
    for v in Avx512 Avx2; do
        grep -qE "^[0-9a-f]+ <ug::sim::ops::$k$v\(" "$dis" || missing="$missing $k$v"
    done
done
if [ -n "$missing" ]; then
    echo "kernel variants missing from $bin:$missing"
    exit 1
fi
names=$(echo "$kernels" | paste -sd '|')
bad=$(awk -v names="$names" '
    function strip(s) { gsub(/ \[clone [^]]*\]/, "", s); return s }
    /^[0-9a-f]+ <.*>:$/ {
        fn = $0; sub(/^[0-9a-f]+ </, "", fn); sub(/>:$/, "", fn); fn = strip(fn)
        checked = fn ~ /^ug::sim::ops::[A-Za-z0-9_]+(Avx512|Avx2|Baseline)\(/ || fn ~ ("^ug::sim::ops::(" names ")\\(")
        next
    }
    checked && /\t(callq?|jmpq?|j[a-z]+) +[0-9a-f]+ </ {
        target = $0; match(target, /\t(callq?|jmpq?|j[a-z]+) +[0-9a-f]+ </); target = substr(target, RSTART + RLENGTH); sub(/>$/, "", target)
        if (target ~ /@plt$/) next
        base = strip(target); sub(/\+0x[0-9a-f]+$/, "", base)
        if (base == fn || target !~ /ug::sim::ops::/) next
        if (base ~ ("^ug::sim::ops::(" names ")(Avx512|Avx2|Baseline)\\(") && fn ~ ("^ug::sim::ops::(" names ")\\(")) next
        print fn " -> " target
    }' "$dis" | sort -u)
if [ -n "$bad" ]; then
    echo "kernel code calls out-of-line helpers of ug::sim::ops (mark each UG_SIM_KERNEL_HELPER):"
    echo "$bad"
    exit 1
fi
echo "$(echo "$kernels" | wc -w) kernels, their variants and dispatchers checked: none calls a helper out of line"
