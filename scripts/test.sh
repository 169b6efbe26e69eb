#!/usr/bin/env bash
# Installs what is missing, builds the package in Release and runs the whole test suite
# through ctest (Boost.Test suites, the command-line tool's checks and the examples).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2
