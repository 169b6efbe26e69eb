#!/usr/bin/env bash
# Installs what is missing, builds the command-line tool and runs it on the built-in sphere
# (subdivided icosahedron, height field): analysis and QuadCover solve; prints the summary and
# writes out/report.json and the textured mesh out/sphere.obj.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2 --target quad_cover
mkdir -p out
build/bin/quad_cover --report out/report.json --out out/sphere.obj "$@"
echo "report written to $(pwd)/out/report.json"
