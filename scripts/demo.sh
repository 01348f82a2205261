#!/usr/bin/env bash
# Installs what is missing, builds, and runs matmesh on a shipped sample: the viewer when a display is
# present, otherwise a headless screenshot of the viewer plus the command-line tool's report.
#   scripts/demo.sh [SHAPE]        (default: assets/plate.json)
set -euo pipefail
cd "$(dirname "$0")/.."
sample=${1:-assets/plate.json}
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2
./build/matmesh info "$sample"
if [[ -n "${DISPLAY:-}" && -x build/matmesh-viewer ]]; then
  exec ./build/matmesh-viewer "$sample"
elif [[ -x build/matmesh-viewer ]]; then
  mkdir -p out
  ./build/matmesh-viewer --headless --screenshot out/demo.png --size 1280x800 "$sample"
  echo "no display: wrote the viewer's picture to out/demo.png"
fi
