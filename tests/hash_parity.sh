#!/usr/bin/env bash
# Native and WebAssembly builds of the core give bit-identical fields: the same --hash for
# the same water-sim command. usage: hash_parity.sh <native water-sim> <wasm water-sim.js>
set -u
native=$1
wasm=$2
[ -x "$native" ] || { echo "FAIL: no native water-sim at $native"; exit 1; }
[ -f "$wasm" ] || { echo "FAIL: no WASM water-sim at $wasm (build the web preset first)"; exit 1; }
passes=0
fails=0
while read -r args; do
  [ -z "$args" ] && continue
  a=$("$native" $args --hash)
  b=$(node "$wasm" $args --hash)
  # The same command stopped at step 0: the run must have changed the field since.
  start=$("$native" $(echo "$args" | sed -E 's/--steps [0-9]+/--steps 0/') --hash)
  if [ "$a" = "$b" ] && [ -n "$a" ] && [ "$a" != "$start" ]; then
    echo "same   $a  $args"
    passes=$((passes + 1))
  else
    echo "FAIL   native $a wasm $b  $args"
    fails=$((fails + 1))
  fi
done <<'CASES'
--scenario cannon --steps 300
--scenario cannon --steps 240 --azimuth 30 --elevation 25 --force 1100 --radius 0.4
--scenario fish --steps 200
--scenario fish --steps 150 --fish 2,-3 --fish-heading 60 --af-mode physical
--scenario drop --steps 200 --af 0.3
--drop 1,2,0.2,1 --steps 500 --kernel 4 --boundary reflect
--drop -3,0,0.1,2 --steps 400 --kernel 8 --boundary absorb --dp 1 --grid 200 --size 30
--scenario cannon --steps 250 --kernel iso --iso-speed 0.8
--scenario fish --steps 150 --kernel iwave --iwave-gain 1.2 --boundary reflect
--drop 1,-2,0.2,1 --steps 300 --weights 0.1,0.3,0.2,0.35,0.1,0.35,0.2,0.3,0.1 --dp 1 --grid 128
--drop 0,0,0.2,1 --steps 200 --weights 0,0.5,0,0.5,0,0.5,0,0.5,0 --kernel custom --scenario drop
--drop 1,-2,0.3,2 --steps 2500 --dp 0.95 --grid 64 --boundary reflect
--drop 1,-2,0.3,2 --steps 2500 --dp 0.95 --grid 64 --kernel 4
--setup refraction --steps 300 --grid 96
--setup lens --steps 300 --grid 161
--setup round-shoal --steps 300 --grid 161 --kernel iso
CASES
# The last two: waves that have died out at Dp 0.95 (issue 20): equation (2)'s flush on both
# builds (the WASM build's SIMD128 loop included), not subnormals on one and zeros on the other.
# The three setups: the wave lab's media, whose rows of one speed the step takes with that
# speed as a constant (LabField::rowSpeed2) and whose other rows read it per cell.
# The recorded hashes (src/tools/README.md, water-sim reference): a change of the core's numbers fails here
# even when both builds change alike. Re-record them only for an intended change of numbers
# (last: issue 20's flush of |h[t+1]| < 2^-64 to 0, which the wave fronts reach). The two
# setups' hashes were recorded before the rows of one speed took their constant: the same numbers.
while read -r want args; do
  [ -z "$want" ] && continue
  got=$("$native" $args --hash)
  if [ "$got" = "$want" ]; then
    echo "pinned $got  $args"; passes=$((passes + 1))
  else
    echo "FAIL   $args: hash $got, recorded $want"; fails=$((fails + 1))
  fi
done <<'PINNED'
0a1a8bce63049686 --scenario cannon --steps 300
15a8cfa358bf073f --scenario fish --steps 200
fdaab9227a468e32 --setup refraction --steps 300 --grid 96
87a87f7fedf17daf --setup lens --steps 300 --grid 161
PINNED
echo "$passes passed, $fails failed"
[ "$fails" -eq 0 ]
