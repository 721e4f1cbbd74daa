#!/bin/sh
# Renders the hicolor PNGs from the SVG (needs rsvg-convert, package librsvg2-bin). The
# PNGs are committed, so building and packaging do not need it; run this after editing
# the SVG.
set -eu
cd "$(dirname "$0")"
for size in 16 22 24 32 48 64 128 256 512; do
    mkdir -p "hicolor/${size}x${size}/apps"
    rsvg-convert -w "$size" -h "$size" org.underglass.Underglass.svg \
        -o "hicolor/${size}x${size}/apps/org.underglass.Underglass.png"
done
