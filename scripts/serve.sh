#!/usr/bin/env bash
# Installs what is missing, builds the playground (build/web) and serves it, printing its URL.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh web
exec node scripts/serve.js "${PORT:-8000}"
