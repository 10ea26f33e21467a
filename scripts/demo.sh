#!/usr/bin/env bash
# The main job on bundled examples: installs what is missing, builds, then
#   1. generates a grid, reports on it, validates it and converts it (VTU for ParaView, OVM);
#   2. generates both sides of each of Bern et al.'s six flips from the 4-cube;
#   3. composes the (3,0)-(0,3) flip from dual operations (AP then FS, the paper's section 3.2), checks the
#      result against the 7-hex side from the 4-cube, and undoes a face shrink;
#   4. extracts the dual of the result: sheets, chords, sheet diagrams (SVG) and a 3D export.
# Outputs go to out/demo/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" >/dev/null
hexdual="$root/build/cli/hexdual"
out="$root/out/demo"
rm -rf "$out"
mkdir -p "$out"

run() { echo "\$ hexdual $*"; "$hexdual" "$@"; echo; }

echo "== 1. a grid"
run generate grid 4 3 2 -o "$out/grid.mesh"
run info "$out/grid.mesh"
run validate "$out/grid.mesh"
run convert "$out/grid.mesh" "$out/grid.vtu"
run convert "$out/grid.mesh" "$out/grid.ovm"

echo "== 2. both sides of Bern's six flips"
for side in 30 03 20 02 10 01 21 12 11a 11b 00a 00b; do
  "$hexdual" --quiet generate flip "$side" -o "$out/flip_$side.mesh"
done
ls "$out"/flip_*.mesh | xargs -n1 basename | tr '\n' ' '; echo; echo

echo "== 3. the (3,0)-(0,3) flip from dual operations"
run generate grid 1 1 1 -o "$out/cube.mesh"
# After the atomic pillow two quads lie on the top face's vertices; the face shrink is legal on one only.
run apply "$out/cube.mesh" -o "$out/pillow.mesh" --op "ap quad@0.5,0.5,1" --op "fs quad@0.5,0.5,1"
run info "$out/pillow.mesh"
run compare "$out/pillow.mesh" "$out/flip_03.mesh"
run apply "$out/pillow.mesh" -o "$out/pillow_without_fs.ovm" --op "fs-inverse quad@0.5,0.5,1"
run validate "$out/pillow_without_fs.ovm" || echo "(expected: an atomic pillow alone is not a cell complex)"; echo

echo "== 4. the dual"
run dual "$out/pillow.mesh" --vtu "$out/pillow_dual"
run sheet-diagram "$out/pillow.mesh" --all -o "$out/pillow_sheets"
echo "Wrote $(find "$out" -type f | wc -l) files to $out (open the .vtu files in ParaView, the .svg in a browser)."
