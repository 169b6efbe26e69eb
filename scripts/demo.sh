#!/usr/bin/env bash
# Installs what is missing, builds the command-line tool and runs it on the built-in sphere
# (subdivided icosahedron, height field): analysis and QuadCover solve; prints the summary and
# writes into out/ the report, the textured mesh (sphere.obj), the tessellated OBJ for any viewer
# (sphere_tessellated.obj, .mtl, _grid.png), the render (sphere.png), the texture domain
# (sphere_texture.svg), and the quad mesh with its render (sphere_quads.obj, sphere_quads.png).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2 --target quad_cover
mkdir -p out
build/bin/quad_cover --report out/report.json --out out/sphere.obj --tessellated out/sphere_tessellated.obj \
  --png out/sphere.png --svg out/sphere_texture.svg --quads out/sphere_quads.obj --quads-png out/sphere_quads.png "$@"
echo "report, OBJ, PNG, SVG and the quad mesh (OBJ and PNG) written to $(pwd)/out/"
