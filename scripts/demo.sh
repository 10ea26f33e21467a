#!/usr/bin/env bash
# The main job on a bundled example: installs what is missing, builds, then generates meshes, reports on them,
# validates and converts them. Outputs go to out/demo/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" >/dev/null
hexdual="$root/build/cli/hexdual"
out="$root/out/demo"
mkdir -p "$out"

run() { echo "\$ hexdual $*"; "$hexdual" "$@"; echo; }

run generate grid 4 3 2 -o "$out/grid.mesh"
run info "$out/grid.mesh"
run validate "$out/grid.mesh"
run convert "$out/grid.mesh" "$out/grid.vtu"
run convert "$out/grid.mesh" "$out/grid.ovm"
for side in 30 03 20 02 10 01 21 12 11a 11b 00a 00b; do
  "$hexdual" generate flip "$side" -o "$out/flip_$side.mesh"
done
run info "$out/flip_03.mesh"
run info "$out/flip_00a.mesh" --json
echo "Wrote $(ls "$out" | wc -l) files to $out (open the .vtu files in ParaView)."
