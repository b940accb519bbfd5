#!/usr/bin/env bash
# water-sim --backend gpu (issue 4 item 4): natively the GPU path gives the CPU's field,
# fields compared through --out: within 1e-5 of the peak (on llvmpipe they are bit-identical),
# the paper's scenarios and a wave lab (walls, slits, a lens, a moving source, a line source);
# the WASM water-sim refuses gpu with exit code 2 and names the choices.
# usage: sim_backend_test.sh <native water-sim> <wasm water-sim.js>   (needs a display: xvfb-run)
set -u
native=$1
wasm=$2
[ -x "$native" ] || { echo "FAIL: no native water-sim at $native"; exit 1; }
[ -f "$wasm" ] || { echo "FAIL: no WASM water-sim at $wasm (build the web preset first)"; exit 1; }
fails=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
while read -r args; do
  [ -z "$args" ] && continue
  if ! "$native" $args --backend gpu --out "$tmp/gpu.bin" > "$tmp/gpu.txt" 2>&1; then
    echo "FAIL   gpu run failed: $(cat "$tmp/gpu.txt")  $args"; fails=$((fails + 1)); continue
  fi
  "$native" $args --backend cpu --out "$tmp/cpu.bin"
  verdict=$(python3 - "$tmp/cpu.bin" "$tmp/gpu.bin" <<'PY'
import struct, sys
a = open(sys.argv[1], 'rb').read(); b = open(sys.argv[2], 'rb').read()
n = len(a) // 4
if n == 0 or len(b) != len(a): print("FAIL sizes", len(a), len(b)); sys.exit()
A = struct.unpack('%df' % n, a); B = struct.unpack('%df' % n, b)
peak = max(abs(x) for x in A); diff = max(abs(x - y) for x, y in zip(A, B))
ok = peak > 1e-4 and diff <= 1e-5 * peak
print(("ok    " if ok else "FAIL  ") + " peak %.6g max|cpu-gpu| %.3g" % (peak, diff))
PY
)
  echo "$verdict  $args"
  case "$verdict" in ok*) ;; *) fails=$((fails + 1)) ;; esac
done <<'EOF_CASES'
--scenario cannon --steps 120 --grid 128
--scenario fish --steps 90 --grid 128 --kernel 4 --boundary reflect
--drop 1,2,0.2,1 --steps 300 --grid 96 --kernel 8 --boundary absorb --sponge 8
--steps 250 --grid 64 --wall x0=-6,z0=-8,x1=-1,z1=-3 --slits x0=-9,z0=3,x1=-1,z1=3,n=2,w=0.8,d=2.4 --medium shape=lens,x=0,z=5,r=2,w=1.5,s=0.5 --source x=0.13,z=-2.71,f=5,a=0.02,vx=0.3 --line-source x0=-7,z0=-6,x1=-2,z1=8,f=4,a=0.01,wave=packet
EOF_CASES
msg=$(node "$wasm" --backend gpu --steps 1 2>&1); rc=$?
if [ $rc -eq 2 ] && [[ "$msg" == *"--backend"* ]] && [[ "$msg" == *"auto|cpu"* ]]; then
  echo "ok     wasm refuses gpu (exit 2): $msg"
else
  echo "FAIL   wasm --backend gpu: exit $rc, message: $msg"; fails=$((fails + 1))
fi
[ $fails -eq 0 ] && echo "all passed" || echo "$fails failed"
exit $((fails > 0))
