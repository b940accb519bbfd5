#!/usr/bin/env bash
# The long soak: a million steps of random shells, fish and dropped spheres at extreme
# parameters (Dp 1, kernel 4, reflecting border, AF at its limits, every edge and volume
# choice), on two grids and several seeds: every step finite, within 1000 m where energy can
# leave (--open 1), resident memory flat. usage: scripts/soak.sh [steps] (default 1000000); builds build/native first.
# SOAK_ALL_FORMS=1 also runs every form of equation (3), not only the default `body`
# (they are known to diverge: see tests/README.md, Soak).
set -uo pipefail
cd "$(dirname "$0")/.."
steps=${1:-1000000}
bash scripts/build.sh native >/dev/null || exit 1
status=0
run() {
  echo "+ water-soak $*"
  build/native/water-soak "$@" || status=1
}
# Open water (energy can leave: Dp < 1 or the absorbing border): heights within 1000 m.
for seed in 1 2 3; do
  run --steps "$steps" --grid 48 --seed $seed --segment 5000 --bound 1000 --open 1 --params afForm=body
done
run --steps "$steps" --grid 128 --seed 4 --segment 5000 --bound 1000 --open 1 --params afForm=body
# Every extreme, closed water included: no NaN or Inf (heights there grow without a bound).
for seed in 5 6; do
  run --steps "$steps" --grid 48 --seed $seed --segment 5000 --bound 1e30 --params afForm=body
done
if [ "${SOAK_ALL_FORMS:-0}" = 1 ]; then
  for form in offset push share; do
    run --steps "$steps" --grid 48 --seed 5 --segment 5000 --bound 1000 --open 1 --params afForm=$form
  done
fi
[ $status -eq 0 ] && echo "soak passed" || echo "soak FAILED"
exit $status
