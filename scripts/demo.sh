#!/usr/bin/env bash
# Installs what is missing, builds, and runs matmesh on a shipped sample: the command-line tool's report,
# mesh (out/demo.msh, out/demo-mesh.svg, out/demo-stats.json) and medial axis (out/demo-mat.json and
# .svg), then the viewer when a display is present, otherwise headless screenshots of its medial-axis and
# offset stages.
#   scripts/demo.sh [SHAPE]        (default: assets/plate.json)
set -euo pipefail
cd "$(dirname "$0")/.."
sample=${1:-assets/plate.json}
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
# Only what the demo runs: the tests and benchmarks are scripts/test.sh's to build.
cmake --build build -j2 --target matmesh-cli matmesh-viewer matmesh-viewer-headless
./build/matmesh info "$sample"
mkdir -p out
./build/matmesh mesh "$sample" -o out/demo.msh --stats out/demo-stats.json
./build/matmesh mesh "$sample" -o out/demo-mesh.svg
echo "wrote the mesh to out/demo.msh and out/demo-mesh.svg, its figures to out/demo-stats.json"
./build/matmesh mat "$sample" -o out/demo-mat.json
./build/matmesh mat "$sample" -o out/demo-mat.svg
echo "wrote the medial axis to out/demo-mat.json and out/demo-mat.svg"
if [[ -n "${DISPLAY:-}" && -x build/matmesh-viewer ]]; then
  exec ./build/matmesh-viewer "$sample"
elif [[ -x build/matmesh-viewer ]]; then
  ./build/matmesh-viewer --headless --screenshot out/demo.png --size 1280x800 --stage mat "$sample"
  ./build/matmesh-viewer --headless --screenshot out/demo-offsets.png --size 1280x800 --stage offsets "$sample"
  echo "no display: wrote the viewer's pictures to out/demo.png (medial axis) and out/demo-offsets.png"
fi
