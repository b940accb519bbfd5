#!/usr/bin/env bash
# Rewrites the generated references in the docs (the parameter table in src/core/README.md,
# water-sim's flags in src/tools/README.md) from the core's tables: builds water-reference in
# build/native, then runs scripts/reference.mjs. The CTest docs_reference checks them.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f build/native/build.ninja ] || cmake --preset native >/dev/null
cmake --build build/native --target water-reference
node scripts/reference.mjs build/native/water-reference
