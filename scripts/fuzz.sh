#!/usr/bin/env bash
# Builds the libFuzzer targets (preset fuzz, build/fuzz: clang-14, ASan + UBSan) and runs each
# for a bounded time: first over its seed corpus in tests/fuzz/corpus/<target>/ (every input
# kept there, the ones that found bugs included, must pass), then new inputs for
# FUZZ_SECONDS (default 20) seconds. New inputs go to build/fuzz/corpus/<target>/, crashes to
# build/fuzz/artifacts/. usage: scripts/fuzz.sh [seconds] [target...]
set -uo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-${FUZZ_SECONDS:-20}}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_cli fuzz_query fuzz_values fuzz_mesh)
bash scripts/build.sh fuzz >/dev/null || { echo "fuzz: build failed"; exit 1; }
status=0
mkdir -p build/fuzz/artifacts
for t in "${targets[@]}"; do
  seeds=tests/fuzz/corpus/$t
  work=build/fuzz/corpus/$t
  mkdir -p "$work"
  if ! build/fuzz/$t -runs=0 "$seeds" >build/fuzz/$t.seeds.log 2>&1; then
    echo "FAIL: $t on its seed corpus (build/fuzz/$t.seeds.log)"; tail -20 build/fuzz/$t.seeds.log
    status=1; continue
  fi
  # NOTE: -rss_limit_mb stays well below the machine; the first corpus folder gets new inputs.
  # Mesh files need more room than a command line (a glTF seed is about 1 KB).
  maxlen=512
  [ "$t" = fuzz_mesh ] && maxlen=4096
  if build/fuzz/$t -max_total_time="$seconds" -rss_limit_mb=2048 -max_len=$maxlen -timeout=10 \
      -print_final_stats=1 -artifact_prefix=build/fuzz/artifacts/$t- "$work" "$seeds" \
      >build/fuzz/$t.log 2>&1; then
    echo "fuzz: $t: $(grep -E '^stat::number_of_executed_units' build/fuzz/$t.log | awk '{print $2}') inputs in ${seconds} s, no failure"
  else
    echo "FAIL: $t found a failing input (build/fuzz/$t.log):"; grep -E 'fuzz check failed|ERROR|runtime error|Test unit written' build/fuzz/$t.log | head -5
    echo "  fix it, then keep the input: cp build/fuzz/artifacts/$t-* tests/fuzz/corpus/$t/"
    status=1
  fi
done
exit $status
