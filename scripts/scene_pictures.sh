#!/usr/bin/env bash
# Regenerates docs/images/<scene>.png, the README's picture of every scene: one fluid-demo frame of each
# at 5,000 particles after the given number of 1/60 s steps (a moment that shows what the scene does).
# Usage: scripts/scene_pictures.sh [build dir, default build]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
demo="$build/bin/fluid-demo"
out="$root/docs/images"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
# scene:steps
for entry in dam_break:45 pool_at_rest:60 floating_crates:120 water_wheel:150 stirred_pool:90 jelly_drop:40 \
             dough_press:150 goo_pour:180 heavy_crate:40 projectile:20 jelly_squeeze:90 spawn_overlap:30 \
             soak_tank:120 zero_gravity:40; do
    scene="${entry%%:*}"
    steps="${entry##*:}"
    "$demo" --scene "$scene" --particles 5000 --steps "$steps" --every "$steps" --frames "$tmp/$scene" >/dev/null 2>&1
    cp "$tmp/$scene/${scene}_00001.png" "$out/$scene.png"
    echo "$out/$scene.png"
done
