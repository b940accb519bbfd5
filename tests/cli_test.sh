#!/usr/bin/env bash
# water-sim's public interface: exit codes, --hash, --out, --csv, --png, --json.
# usage: cli_test.sh <water-sim command...>   (e.g. build/native/water-sim, or node water-sim.js)
set -u
sim=("$@")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
passes=0
check() {  # check <description> <command...>: passes when the command succeeds
  local what=$1; shift
  if "$@"; then passes=$((passes + 1)); else echo "FAIL: $what"; fails=$((fails + 1)); fi
}

bad() {  # bad <expected message start> <args...>: exit code 2, one line on stderr naming the flag
  local expect=$1; shift
  "${sim[@]}" "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  [ "$rc" -eq 2 ] || { echo "  exit code $rc for $*"; return 1; }
  [ "$(wc -l <"$tmp/err")" -eq 1 ] || { echo "  not one line: $(cat "$tmp/err")"; return 1; }
  grep -qF -- "$expect" "$tmp/err" || { echo "  got: $(cat "$tmp/err")"; return 1; }
}
check "--dp out of range" bad "--dp: '3' is out of range [0, 1]" --dp 3
check "--grid not an integer" bad "--grid: '12.5' is out of range [8, 4096]" --grid 12.5
check "--boundary choice" bad "--boundary: 'wall' is not one of reflect|absorb" --boundary wall
check "--kernel choice" bad "--kernel: '6' is not one of 4|8" --kernel 6
check "--probe outside" bad "--probe x: '11' is out of range [-10, 10] m" --probe 11,0
# Numbers are decimal and a flag is given once (the same on the native and the WASM build).
check "--grid hex" bad "--grid: '0x80' is not a decimal number; range [8, 4096] vertices (an integer)" --grid 0x80
check "--grid space" bad "--grid: ' 96' is not a decimal number" --grid " 96"
check "--dt hex float" bad "--dt: '0x1p-10' is not a decimal number; range [0.0001, 0.1] s" --dt 0x1p-10
check "--dp underflow" bad "--dp: '1e-400' is not a decimal number; range [0, 1]" --dp 1e-400
check "flag twice" bad "--dp: given twice ('0.5', then '0.7')" --dp 0.5 --dp 0.7
check "--drop-sphere radius (one rule with the page)" bad "--drop-sphere radius: '1.5' is out of range [0.05, 1] m" --drop-sphere 0,0,1.5,1
check "--drop-sphere height" bad "--drop-sphere height: '60' is out of range [0, 50] m" --drop-sphere 0,0,0.3,60
check "--force too big" bad "--force: '9000' is out of range [10, 5000] N s" --force 9000
check "unknown flag" bad "unknown flag '--wind'" --wind 3
check "--af-form choice" bad "--af-form: 'sum' is not one of offset|push|body|share" --af-form sum
check "--material choice" bad "--material: 'wood' is not one of custom|brick|stone|iron|steel|lead" --material wood
check "--softness range" bad "--softness: '9' is out of range [0, 4] cells" --softness 9
check "--volume choice" bad "--volume: 'on' is not one of keep|free" --volume on

# Equation (3) through the CLI (PAPER.md section 3): a vertical drop at Dp 1 leaves more wave
# energy the larger AF (form body); the rejected form offset has its least at AF 0.
energy() {  # energy <args...>: the CSV energy column's last value
  "${sim[@]}" --grid 64 --size 10 --dp 1 --drop-sphere 0,0,0.4,1.5 --steps 60 --csv "$tmp/e.csv" "$@" >/dev/null &&
    tail -1 "$tmp/e.csv" | cut -d, -f6
}
eneg=$(energy --af -0.3); ezero=$(energy --af 0); epos=$(energy --af 0.3)
check "body: energy rises with AF ($eneg < $ezero < $epos)" awk -v a="$eneg" -v b="$ezero" -v c="$epos" 'BEGIN {exit !(a + 0 > 0 && a < b && b < c)}'
oneg=$(energy --af -0.3 --af-form offset); ozero=$(energy --af 0 --af-form offset)
check "offset: AF -0.3 makes more energy than AF 0 ($oneg > $ozero)" awk -v a="$oneg" -v b="$ozero" 'BEGIN {exit !(a > b)}'
# A lead shell is heavier than a brick one of the same size: the same impulse gives it less speed.
"${sim[@]}" --grid 64 --scenario cannon --material lead --force 2500 --steps 200 --json >"$tmp/lead.json"
"${sim[@]}" --grid 64 --scenario cannon --material brick --force 2500 --steps 200 --json >"$tmp/brick.json"
check "materials change where the shell lands" test "$(cat "$tmp/lead.json")" != "$(cat "$tmp/brick.json")"

n=48
"${sim[@]}" --grid $n --size 10 --sponge 8 --steps 30 --drop 0,0,0.2,1 --probe 0,0 --probe 2,1 \
  --csv "$tmp/run.csv" --out "$tmp/field.f32" --png "$tmp/field.png" --hash >"$tmp/hash"
check "run exits 0" test $? -eq 0
check "--hash prints 16 hex digits on its own line" grep -qxE '[0-9a-f]{16}' "$tmp/hash"
check "--out holds N*N float32" test "$(stat -c %s "$tmp/field.f32")" -eq $((n * n * 4))
check "--csv header" grep -qx 'step,time,min,max,mean,energy,probe_0_0,probe_2_1' <(head -1 "$tmp/run.csv")
check "--csv a row per step (0..30)" test "$(wc -l <"$tmp/run.csv")" -eq 32
check "--csv the drop is a dent at step 0" awk -F, 'NR==2 && $3 < -0.15 && $7 < -0.15 {ok=1} END {exit !ok}' "$tmp/run.csv"
check "--png is a PNG" test "$(head -c 8 "$tmp/field.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a

# The same run twice gives the same hash; a different one does not.
h2=$("${sim[@]}" --grid $n --size 10 --sponge 8 --steps 30 --drop 0,0,0.2,1 --hash)
h3=$("${sim[@]}" --grid $n --size 10 --sponge 8 --steps 31 --drop 0,0,0.2,1 --hash)
check "hash is repeatable" test "$h2" = "$(cat "$tmp/hash")"
check "hash changes with the field" test "$h3" != "$h2"

# --json names each body's first impact; --png-step writes one image per step asked.
"${sim[@]}" --grid 64 --scenario cannon --steps 120 --json --png "$tmp/c.png" --png-step 80 \
  --png-step 100 --csv "$tmp/c.csv" >"$tmp/c.json"
check "cannon --json impact" grep -qE '"kind":"shell","contacts":1,"impact":\{"x":[-0-9.e]+,"z":[-0-9.e]+,"step":[0-9]+\}' "$tmp/c.json"
check "--png-step images" test -s "$tmp/c-step80.png" -a -s "$tmp/c-step100.png"
check "--csv body columns" grep -q ',b0_x,b0_y,b0_z,b0_touching$' <(head -1 "$tmp/c.csv")
check "--csv body gone: empty cells" grep -qE ',,,,$' <(tail -1 "$tmp/c.csv")

echo "$passes passed, $fails failed"
[ "$fails" -eq 0 ]
