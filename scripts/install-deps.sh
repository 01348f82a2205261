#!/usr/bin/env bash
# Installs the Debian 12 packages matmesh needs to build, test and benchmark.
# Idempotent: when every package is present it returns in well under a second.
#   scripts/install-deps.sh            core + viewer + tests
#   scripts/install-deps.sh --bench    also the GPL peers used only in bench/ (CGAL, Gmsh)
#   scripts/install-deps.sh --fuzz     also clang and its sanitizer runtime for the libFuzzer targets
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  # core
  libglm-dev nlohmann-json3-dev libcli11-dev libdime-dev libpugixml-dev libboost-dev
  # viewer (libopengl-dev: GLVND's libOpenGL.so, which CMake prefers for OpenGL::GL; no -dev package
  # pulls it in without recommends)
  libglfw3-dev libimgui-dev libstb-dev libosmesa6-dev libgl-dev libopengl-dev libegl-dev xvfb xauth
  # tests (meshio and Gmsh read the written meshes back)
  doctest-dev python3 python3-meshio python3-gmsh
)
for option in "$@"; do
  case "$option" in
    --bench) packages+=(libbenchmark-dev libcgal-dev libgmp-dev libmpfr-dev libgmsh-dev) ;;
    --fuzz) packages+=(clang libclang-rt-14-dev) ;;
    *) echo "usage: $0 [--bench] [--fuzz]" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "installing: ${missing[*]}"
sudo=""
[[ $(id -u) -ne 0 ]] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
