#!/usr/bin/env bash
# Configures and builds the presets named (default: native web) into build/<preset>.
set -euo pipefail
cd "$(dirname "$0")/.."
export NODE_PATH=/usr/share/nodejs  # Debian's emscripten needs Debian's acorn
presets=("$@")
[ ${#presets[@]} -gt 0 ] || presets=(native web)
for preset in "${presets[@]}"; do
  [ -f "build/$preset/build.ninja" ] || cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
done
