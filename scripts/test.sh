#!/usr/bin/env bash
# Installs what is missing, builds everything (Release) and runs every test through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2
export GALLIUM_DRIVER=llvmpipe
ctest --test-dir build --output-on-failure -j2 --timeout 900
