#!/usr/bin/env bash
# Reproduces bench/results/mat.md: installs the benchmark peers (CGAL, Gmsh, Google Benchmark; GPL, used
# in bench/ only), builds build-bench in Release without the viewer and the tests, and runs the medial
# axis benchmark against Boost.Polygon and CGAL. Every option goes to the benchmark, e.g.
#   scripts/bench.sh --max 100000            sizes up to 1e5 only (the 1e6 runs take the longest)
#   scripts/bench.sh --families star --runs 3
#   scripts/bench.sh --no-write              print the table without touching bench/results
#   scripts/bench.sh --help                  every option
# Use a quiet machine: the numbers are wall times of single-threaded runs.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --bench
cmake -S . -B build-bench -DMATMESH_BENCH=ON -DMATMESH_VIEWER=OFF -DMATMESH_TESTS=OFF \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build-bench -j2 --target matmesh-bench-mat
exec ./build-bench/matmesh-bench-mat "$@"
