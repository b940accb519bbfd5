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

# The filter lab (issue 13): --weights, --filter-report, refusal and the stopped blow-up.
check "--weights count" bad "--weights: expected 9 numbers" --weights 0,0.5,0
# One syntax for the weights (the URL's read the same way, filter_lab.test.mjs): no hex, no
# empty entry.
check "--weights: hex is no number" bad "--weights: weight 0 (w00) '0x10' is not a number" --weights 0x10,0,0,0,0,0,0,0,0
check "--weights: an empty entry" bad "--weights: weight 1 (w01) '' is not a number" --weights 0,,0,0,0,0,0,0,0
check "--weights NaN names the weight" bad "--weights: weight 4 (w11) 'nan' is not a number" --weights 0,0.5,0,0.5,nan,0.5,0,0.5,0
check "--weights too large names the weight" bad "--weights: weight 8 (w22: '4.5' is out of range [-4, 4])" --weights 0,0.5,0,0.5,0,0.5,0,0.5,4.5
check "unstable iso refused" bad "--kernel: the filter iso is unstable: the checkerboard mode" --kernel iso --iso-speed 0.9 --dp 1
check "--kernel iso listed" bad "is not one of 4|8|iso|custom|iwave" --kernel round
"${sim[@]}" --filter-report --kernel iso --iso-speed 0.5 --dp 1 >"$tmp/report.json"
check "--filter-report iso: sum 2, S in [2 - 16 c^2 / 3, 2], long-wave speed c" grep -qE '"sum":2,"symbolMin":0\.6666[0-9]*,"symbolMax":2,.*"stable":true,.*"speedAxis":0\.5000' "$tmp/report.json"
w8=0.25,0.25,0.25,0.25,0,0.25,0.25,0.25,0.25
check "custom with the weights of 8 is kernel 8 (same hash)" test "$("${sim[@]}" --scenario cannon --steps 200 --grid 64 --hash)" = "$("${sim[@]}" --scenario cannon --steps 200 --grid 64 --weights $w8 --hash)"
"${sim[@]}" --grid 32 --dp 1 --boundary reflect --kernel iso --iso-speed 1 --allow-unstable yes --drop 0,0,0.1,3 --steps 500 --hash >"$tmp/blow" 2>"$tmp/blow.err"
check "allowed blow-up: exit 3" test $? -eq 3
check "allowed blow-up: stopped, measured against predicted" grep -qE "stopped at step [0-9]+: the peak \|h\| reached .* \(predicted 3\.0000\)" "$tmp/blow.err"
check "allowed blow-up: the hash is still printed (no NaN)" grep -qxE '[0-9a-f]{16}' "$tmp/blow"

# Equation (3) through the CLI (the paper's sentences on AF): a vertical drop at Dp 1 leaves more wave
# energy the larger AF (form body); the rejected form offset has its least at AF 0.
energy() {  # energy <args...>: the CSV energy column's last value
  "${sim[@]}" --grid 64 --size 10 --dp 1 --drop-sphere 0,0,0.4,1.5 --steps 60 --csv "$tmp/e.csv" "$@" >/dev/null &&
    tail -1 "$tmp/e.csv" | cut -d, -f6
}
eneg=$(energy --af -0.3); ezero=$(energy --af 0); epos=$(energy --af 0.3)
check "body: energy rises with AF ($eneg < $ezero < $epos)" awk -v a="$eneg" -v b="$ezero" -v c="$epos" 'BEGIN {exit !(a + 0 > 0 && a < b && b < c)}'
oneg=$(energy --af -0.3 --af-form offset); ozero=$(energy --af 0 --af-form offset)
check "offset: AF -0.3 makes more energy than AF 0 ($oneg > $ozero)" awk -v a="$oneg" -v b="$ozero" 'BEGIN {exit !(a > b)}'
# A lead shell is heavier than a brick one of the same size: the same impulse gives it less speed,
# so it lands nearer the cannon. Where, from the documented model (src/core/README.md, "The experiments"):
# pivot (0, 1.5, -L/2), barrel 1 m along the launch direction, v0 = J / m (at most 60 m/s),
# m = density 4/3 pi r^3 (brick 1900, lead 11340 kg/m^3), gravity 9.81 and no drag in the air;
# the first touch is when the centre is r above the rest level. The ballistic formula gives
# t = (vy + sqrt(vy^2 + 2 g (y0 - r))) / g and z = z0 + vh t. The CLI reports the end of the
# first step that touches, so z may be up to vh dt past it, plus 0.05 m for the sub-stepped
# Euler flight (g h t / 2 with h <= dt / 3 is under 0.03 m here).
landing() {  # landing <material>: "x z step" of the shell's first impact
  "${sim[@]}" --grid 64 --scenario cannon --material "$1" --force 1000 --steps 200 --json |
    sed -n 's/.*"impact":{"x":\([^,]*\),"z":\([^,]*\),"step":\([0-9]*\)}.*/\1 \2 \3/p'
}
ballistic() {  # ballistic <density> <x z step>: exit 0 when the impact is the formula's
  awk -v d="$1" -v got="$2" 'BEGIN {
    split(got, a, " "); if (a[3] == "") exit 1
    pi = 3.14159265358979; g = 9.81; r = 0.25; L = 20; el = 30 * pi / 180; J = 1000; dt = 1 / 60
    m = d * 4 / 3 * pi * r ^ 3; v = J / m; if (v > 60) v = 60
    vy = v * sin(el); vh = v * cos(el); y0 = 1.5 + sin(el); z0 = -L / 2 + cos(el)
    t = (vy + sqrt(vy * vy + 2 * g * (y0 - r))) / g; z = z0 + vh * t
    dz = a[2] - z; dstep = a[3] * dt - t
    printf "  density %s: impact z %s (formula %.3f, tolerance %.3f), step %s (formula t %.3f s)\n", d, a[2], z, vh * dt + 0.05, a[3], t
    exit !(a[1] * a[1] < 1e-6 && dz * dz <= (vh * dt + 0.05) ^ 2 && dstep * dstep <= (dt + 0.01) ^ 2)
  }'
}
lead=$(landing lead); brick=$(landing brick)
check "lead lands where the ballistic formula puts it ($lead)" ballistic 11340 "$lead"
check "brick lands where the ballistic formula puts it ($brick)" ballistic 1900 "$brick"
check "the heavier lead shell lands nearer the cannon than brick" awk -v a="$lead" -v b="$brick" 'BEGIN {split(a, x, " "); split(b, y, " "); exit !(x[2] != "" && y[2] != "" && x[2] + 0 < y[2] - 5)}'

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

# Simulated values after step 0, against expectations from outside the code:
# (a) Dp 1 with walls conserves the discrete energy (src/core/README.md, Energy): the last row within 1e-3.
"${sim[@]}" --grid 48 --size 10 --dp 1 --boundary reflect --drop 0,0,0.2,1.5 --steps 300 \
  --csv "$tmp/e1.csv" >/dev/null
check "Dp 1, reflect: energy at step 300 within 1e-3 of step 0" awk -F, \
  'NR==2 {e0=$6} END {exit !(e0 > 0 && ($6 - e0) / e0 < 1e-3 && (e0 - $6) / e0 < 1e-3)}' "$tmp/e1.csv"
check "Dp 1, reflect: the mean level stays (volume)" awk -F, \
  'NR==2 {m0=$5} END {d=$5-m0; exit !(d < 1e-5 && d > -1e-5 && m0 < 0)}' "$tmp/e1.csv"
# (b) every mode of (1)-(2) has |lambda| = sqrt(Dp): at Dp 0.9 the energy after 60 steps is
# about 0.9^60 = 0.0018 of its start (within a factor 4 either way), and below 1e-3 after 100.
"${sim[@]}" --grid 48 --size 10 --dp 0.9 --boundary reflect --drop 0,0,0.2,1.5 --steps 100 \
  --csv "$tmp/e2.csv" >/dev/null
check "Dp 0.9: energy decays as Dp^k" awk -F, 'NR==2 {e0=$6} NR==62 {r=$6/e0} END {
  exit !(r > 0.0018 / 4 && r < 0.0018 * 4 && $6 / e0 < 1e-3)}' "$tmp/e2.csv"
# (c) the default shot lands where the parabola says: from the muzzle (0, 1.5 + sin 30,
# -10 + cos 30) at v0 = 850 / (1500 * 4/3 pi 0.25^3) = 8.658 m/s, the sphere's bottom reaches
# y = 0 after t = 1.184 s: z = -0.26 m, x = 0, in step 71 or 72.
"${sim[@]}" --scenario cannon --steps 100 --json >"$tmp/shot.json"
check "cannon: impact at the parabola's landing point" python3 -c '
import json, sys
b = json.load(open(sys.argv[1]))["bodies"][0]["impact"]
sys.exit(not (abs(b["x"]) < 0.01 and abs(b["z"] + 0.26) < 0.15 and 70 <= b["step"] <= 73))' "$tmp/shot.json"
# (d) the probe at the dent's centre (vertex 48 of 97) reads its depth at step 0; the 3x3
# filter moves a disturbance at most one cell a step, so 30 steps after a dent of radius 1 m
# (5.05 cells) nothing has reached 7.5 m (37.9 cells), while the ring (0.866 cells/step) has
# passed 5.2 m.
"${sim[@]}" --grid 97 --size 19 --dp 1 --boundary reflect --drop 0,0,0.3,1 --probe 0,0 --probe 5.2,0 \
  --probe 7.5,0 --steps 30 --csv "$tmp/ring.csv" >/dev/null
check "probes: the dent's depth at step 0; at step 30 the ring past 5.2 m, nothing at 7.5 m" awk -F, '
  NR==2 {c0=$7; f0=$8} NR==32 {f=$8; g=$9} END {
  exit !(c0 < -0.2999 && c0 > -0.3001 && f0 == 0 && (f > 1e-3 || f < -1e-3) && g == 0)}' "$tmp/ring.csv"

# Floating bodies (issue 10): the kinds by name from the core's table; a floater rests at its
# draft (the buoy's 0.3 m ball half under: centre of mass 6 cm below the rest level) and its
# CSV columns follow every other column.
check "--float kind" bad "--float: kind 'submarine' is not a kind that floats; valid kinds: buoy|boat|duck|mesh" --float submarine,0,0
check "--float fish is not placeable" bad "--float: kind 'fish' is not a kind that floats" --float fish,0,0
check "--float x range" bad "--float x: '40' is out of range [-10, 10] m" --float buoy,40,0
check "--float heading range" bad "--float heading: '400' is out of range [-360, 360] deg" --float buoy,0,0,400
check "--float mesh needs --mesh" bad "--float mesh: needs --mesh FILE" --float mesh,0,0
check "--scenario choice" bad "--scenario: 'storm' is not one of none|drop|cannon|fish|float" --scenario storm
"${sim[@]}" --grid 64 --float buoy,1,2 --float duck,-3,0,90 --steps 3 --csv "$tmp/float.csv" >/dev/null
check "--float: columns after the others, the buoy at its draft, the duck turned 90 deg" awk -F, '
  NR==1 {ok = ($15 == "b0_tilt" && $16 == "b0_heading" && $17 == "b0_level" && $18 == "b1_tilt" && $7 == "b0_x" && $14 == "b1_touching")}
  NR==2 {y0 = $8; h1 = $19}
  END {exit !(ok && y0 < -0.0599 && y0 > -0.0601 && h1 > 89.99 && h1 < 90.01)}' "$tmp/float.csv"
"${sim[@]}" --grid 96 --scenario float --steps 120 --json >"$tmp/float.json"
check "--scenario float: a buoy, a boat, a duck and the shot" python3 -c '
import json, sys
kinds = [b["kind"] for b in json.load(open(sys.argv[1]))["bodies"]]
sys.exit(kinds != ["buoy", "boat", "duck", "shell"])' "$tmp/float.json"

# Your own object: --mesh FILE (a closed 1 x 0.5 x 0.4 box, scaled to 2 m: 1.6 m^3), dropped at
# (0, 0) from 1 m; its kind is "mesh"; bad files and options are refused naming the problem.
printf 'v -0.5 -0.25 -0.2\nv 0.5 -0.25 -0.2\nv 0.5 0.25 -0.2\nv -0.5 0.25 -0.2\nv -0.5 -0.25 0.2\nv 0.5 -0.25 0.2\nv 0.5 0.25 0.2\nv -0.5 0.25 0.2\nf 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n' >"$tmp/box.obj"
"${sim[@]}" --grid 64 --mesh "$tmp/box.obj" --mesh-size 2 --mesh-density 400 --mesh-spheres 6 --steps 60 --json \
  >"$tmp/mesh.json" 2>"$tmp/mesh.err"
check "--mesh: the box dropped in as kind mesh, its volume and mass reported" python3 -c '
import json, re, sys
b = json.load(open(sys.argv[1]))["bodies"]
m = re.search(r"obj, 12 triangles, ([0-9.]+) m\^3, ([0-9.]+) kg, 6 spheres", open(sys.argv[2]).read())
sys.exit(not (len(b) == 1 and b[0]["kind"] == "mesh" and b[0]["impact"] and m and abs(float(m.group(1)) - 1.6) < 1e-3 and abs(float(m.group(2)) - 640) < 0.5))' "$tmp/mesh.json" "$tmp/mesh.err"
printf 'not a mesh\n' >"$tmp/bad.obj"
check "--mesh: a file without triangles" bad "--mesh: $tmp/bad.obj: the file holds no triangles" --mesh "$tmp/bad.obj"
check "--mesh: a missing file" bad "--mesh: cannot read '$tmp/none.obj'" --mesh "$tmp/none.obj"
check "--mesh-spheres range" bad "--mesh-spheres: '65' is out of range [1, 64]" --mesh "$tmp/box.obj" --mesh-spheres 65
check "--mesh-density range" bad "--mesh-density: '5' is out of range [10, 20000] kg/m^3" --mesh "$tmp/box.obj" --mesh-density 5

# One version (issue 21 item 3): --version prints CMake's project version; --help lists every
# scenario the flag accepts, and each one listed runs.
want=$(sed -n 's/^project(Sumyeon VERSION \([0-9.]*\).*/\1/p' "$(dirname "$0")/../CMakeLists.txt")
check "--version: the CMake project version" test "$("${sim[@]}" --version)" = "water-sim $want"
listed=$("${sim[@]}" --help | sed -n 's/^  --scenario S  *\([a-z|]*\)$/\1/p')
check "--help lists the five scenarios" test "$listed" = "none|drop|cannon|fish|float"
for s in ${listed//|/ }; do
  check "--scenario $s (listed in --help) runs" bash -c '"$@" >/dev/null' _ "${sim[@]}" --grid 64 --scenario "$s" --steps 2 --hash
done

echo "$passes passed, $fails failed"
[ "$fails" -eq 0 ]
