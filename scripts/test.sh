#!/usr/bin/env bash
# Installs what is missing, builds both targets and runs every test: the native CTest suite
# (core, tools, native-vs-WASM hashes and the GL path under Xvfb) and the browser suite
# (headless Chromium through Playwright).
set -uo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh || exit 1
bash scripts/build.sh native web || exit 1

status=0
# NOTE: the GL tests need a display; xvfb-run gives them one (Mesa llvmpipe renders).
xvfb-run -a ctest --preset native -j2 || status=1
if [ -f package.json ]; then
  npm test || status=1
fi
[ $status -eq 0 ] && echo "all test suites passed" || echo "some tests FAILED"
exit $status
