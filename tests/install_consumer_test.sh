#!/usr/bin/env bash
# Installs the project into a temporary prefix and builds and runs examples/embed_box2d against the
# installed package, as a game would (find_package(b2fluid)). Arguments: build dir, source dir.
set -euo pipefail
build="$1"
source="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > /dev/null
cmake -S "$source/examples/embed_box2d" -B "$work/example" -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$work/example" -j2 > /dev/null
"$work/example/embed_box2d"
