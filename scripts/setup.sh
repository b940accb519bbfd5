#!/usr/bin/env bash
# Installs what Sumyeon needs on Debian/Ubuntu and is missing: compilers and libraries from
# apt, the browser-test packages from the npm lockfile. Quick when everything is there.
set -euo pipefail
cd "$(dirname "$0")/.."

# Tools count as present when their command is on PATH (Node.js may come from elsewhere than
# Debian, and Debian's npm would conflict with it); libraries are asked of dpkg.
declare -A commands=([cmake]=cmake [ninja-build]=ninja [g++]=g++ [pkg-config]=pkg-config
  [emscripten]=emcc [nodejs]=node [npm]=npm [chromium]=chromium [xvfb]=xvfb-run
  [xauth]=xauth [python3]=python3 [clang-14]=clang++-14)
packages=(cmake ninja-build g++ pkg-config libgtest-dev libglm-dev libglfw3-dev libgles-dev
  libegl-dev libgl1-mesa-dri emscripten nodejs npm chromium xvfb xauth python3
  clang-14 libclang-rt-14-dev libstb-dev libtinyobjloader-dev libtinygltf-dev
  nlohmann-json3-dev fonts-noto-cjk)
# clang-14 and libclang-rt-14-dev: the libFuzzer targets (preset fuzz); gcc's own ASan and
# UBSan runtimes come with g++ (preset asan). fonts-noto-cjk: Hangul in the browser tests and
# screenshots of the page in Korean (lang=ko). libstb-dev: stb_image_write for PNG output.
# libtinyobjloader-dev, libtinygltf-dev (+ nlohmann-json3-dev, which tiny_gltf.h includes): the
# OBJ and glTF importers of "your own object", natively and (header-only) in the WASM build.
missing=()
for p in "${packages[@]}"; do
  if [ -n "${commands[$p]:-}" ] && command -v "${commands[$p]}" >/dev/null 2>&1; then continue; fi
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# npm packages exactly as the lockfile says, re-installed only when the lockfile changed.
if [ -f package-lock.json ]; then
  stamp=node_modules/.sumyeon-lock
  if [ ! -f "$stamp" ] || ! cmp -s package-lock.json "$stamp"; then
    echo "setup: npm ci"
    npm ci --no-audit --no-fund
    cp package-lock.json "$stamp"
  fi
fi
