#!/usr/bin/env bash
# Installs what is missing, builds native, web and asan and runs every test: the native CTest suite
# (core, tools, native-vs-WASM hashes, a short soak and the GL path under Xvfb), the same
# core suite under AddressSanitizer + UBSan (build/asan), the libFuzzer targets for a bounded
# time (build/fuzz) and the browser suite (headless Chromium through Playwright).
set -uo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh || exit 1
bash scripts/build.sh native web asan || exit 1

status=0
# NOTE: the GL tests need a display; xvfb-run gives them one (Mesa llvmpipe renders).
xvfb-run -a ctest --preset native -j2 || status=1
# The same core, tools and core tests under AddressSanitizer + UBSan (the WASM tests need no
# second run: they are the web build's).
ctest --preset asan -j2 -E wasm || status=1
# libFuzzer: each target over its corpus, then FUZZ_SECONDS (default 20) of new inputs.
bash scripts/fuzz.sh "${FUZZ_SECONDS:-20}" || status=1
# Mutation testing, not by default: SUMYEON_MUTATE=1 bash scripts/test.sh runs the core's list
# (tests/mutation/mutants.txt: 121 edits, about half a minute each on 2 cores) and the web
# layer's (mutants_web.txt: each runs the browser test files it names).
if [ "${SUMYEON_MUTATE:-0}" = 1 ]; then
  python3 scripts/mutate.py || status=1
  python3 scripts/mutate.py --file tests/mutation/mutants_web.txt || status=1
fi
if [ -f package.json ]; then
  npm test || status=1
fi
[ $status -eq 0 ] && echo "all test suites passed" || echo "some tests FAILED"
exit $status
