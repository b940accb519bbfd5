#!/usr/bin/env bash
# The native window's --setup (issue 22 item 5): a gallery setup and a file open with their
# lab; a flag given wins over the setup's parameter; a bad name and a bad file are refused
# naming the field, with exit status 2. Runs under the ctest's X server (xvfb-run -a).
set -u
app="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
check() { if ! grep -q -- "$2" <<<"$1"; then echo "FAIL: expected '$2' in: $1"; fail=1; fi; }
out=$("$app" --setup double-slit --grid 96 --frames 2 2>&1); rc=$?
[ $rc -eq 0 ] || { echo "FAIL: double-slit exited $rc: $out"; fail=1; }
check "$out" "setup double-slit: 2 lab items, grid 96"
printf '{"params": {"grid": 80, "boundary": "reflect"}, "do": [{"action": "disc", "x": 1, "z": 0, "r": 0.5}, {"action": "source", "x": -2, "z": 0, "f": 1, "a": 0.02}]}' > "$dir/mine.json"
out=$("$app" --setup "$dir/mine.json" --frames 2 2>&1); rc=$?
[ $rc -eq 0 ] || { echo "FAIL: the file exited $rc: $out"; fail=1; }
check "$out" "setup (file): 2 lab items, grid 80"
out=$("$app" --grid 64 --setup "$dir/mine.json" --frames 1 2>&1)
check "$out" "grid 64"
out=$("$app" --setup no-such --frames 1 2>&1); rc=$?
[ $rc -eq 2 ] || { echo "FAIL: a bad name exited $rc"; fail=1; }
check "$out" "'no-such' is neither a setup of the gallery nor a file"
printf '{"do": [{"action": "wall", "x0": 1}]}' > "$dir/bad.json"
out=$("$app" --setup "$dir/bad.json" --frames 1 2>&1); rc=$?
[ $rc -eq 2 ] || { echo "FAIL: a bad file exited $rc"; fail=1; }
check "$out" "do\[0\]"
[ $fail -eq 0 ] && echo "app --setup: all checks passed"
exit $fail
