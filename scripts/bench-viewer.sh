#!/usr/bin/env bash
# Reproduces bench/results/viewer.md: installs the dependencies (install-deps.sh --bench, as
# scripts/bench.sh), builds build-bench-viewer in Release with the viewer and without the tests, and runs
# the viewer benchmark: headless frame rates of every stage on the largest shipped sample and the
# latency from a new threshold angle to its picture on the largest glyph, on OSMesa with no X server.
# Every option goes to the benchmark, e.g.
#   scripts/bench-viewer.sh --frames 60 --runs 3
#   scripts/bench-viewer.sh --no-write          print the tables without touching bench/results
#   scripts/bench-viewer.sh --help              every option
# Use a quiet machine: the numbers are wall times, the rasteriser single-threaded (LP_NUM_THREADS=0).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --bench
cmake -S . -B build-bench-viewer -DMATMESH_BENCH=ON -DMATMESH_VIEWER=ON -DMATMESH_TESTS=OFF \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build-bench-viewer -j2 --target matmesh-bench-viewer
exec ./build-bench-viewer/matmesh-bench-viewer "$@"
