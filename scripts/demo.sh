#!/usr/bin/env bash
# The main job on bundled examples: installs what is missing, builds, then
#   1. generates a grid, reports on it, validates it and converts it (VTU for ParaView, OVM, Abaqus with its
#      sides as surfaces);
#   2. generates both sides of each of Bern et al.'s six flips from the 4-cube;
#   3. composes the (3,0)-(0,3) flip from dual operations (AP then FS, the paper's section 3.2), checks the
#      result against the 7-hex side from the 4-cube, and undoes a face shrink;
#   4. extracts the dual of the result: sheets, chords, sheet diagrams (SVG) and a 3D export;
#   5. applies all six flips in both directions, each as its recipe of dual operations (data/flips/; the
#      (1,1) flip also with the two-quad open-collapse alone, data/flips/two-quad-oc/), on the
#      sides built from the 4-cube and inside a grid, verifies every result against the other side (exact
#      isomorphism with the boundary fixed, and the validator), writes every recipe's states with their
#      sheet diagrams (out/demo/flips/steps_SIDE/steps.md) and a report (out/demo/flips/report.md);
#   6. flips at a corner of a grid whose sides carry boundary-condition labels, which the flip keeps;
#   7. composes the (3,0)-(0,3) flip again from Python (examples/pillow_then_shrink.py, the module in
#      build/python/), smooths it valid and writes it.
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
run generate grid 4 3 2 --label-sides -o "$out/grid_sides.mesh"
run convert "$out/grid_sides.mesh" "$out/grid_sides.inp"   # Abaqus: the sides as *SURFACE LABEL_1..6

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
echo "== 5. Bern's six flips, both ways, as compositions of AP, OC and FS"
flips="$out/flips"
mkdir -p "$flips"
report="$flips/report.md"
{
  echo "# Bern's flips as compositions of the dual operations"
  echo
  echo "Each side is built from the 4-cube (hexdual generate flip), flipped by its recipe (hexdual flip), and the"
  echo "result compared with the other side, isomorphism with the boundary fixed (hexdual compare --fix-boundary)."
  echo
  echo "| from | to | operations | hexes before -> after | other side, boundary fixed | valid |"
  echo "|---|---|---|---|---|---|"
} >"$report"
other() { case $1 in 30) echo 03;; 03) echo 30;; 20) echo 02;; 02) echo 20;; 10) echo 01;; 01) echo 10;;
  21) echo 12;; 12) echo 21;; 11a) echo 11b;; 11b) echo 11a;; 00a) echo 00b;; 00b) echo 00a;; esac; }
for side in 30 03 20 02 10 01 21 12 00a 00b 11a 11b; do
  to=$(other "$side")
  if ! "$hexdual" flip --recipe-of "$side" >"$flips/$side.recipe" 2>/dev/null; then
    rm -f "$flips/$side.recipe"
    echo "| $side | $to | no composition known (docs/flips.md) | | | |" >>"$report"
    echo "$side -> $to: no composition of AP, OC and FS is known"
    continue
  fi
  run flip "$out/flip_$side.mesh" --from "$side" -o "$flips/${side}_to_$to.mesh"
  if "$hexdual" --quiet compare "$flips/${side}_to_$to.mesh" "$out/flip_$to.mesh" --fix-boundary; then same=yes; else same=NO; fi
  if "$hexdual" --quiet validate "$flips/${side}_to_$to.mesh"; then valid=yes; else valid=NO; fi
  steps=$(grep -cv '^\(#\|from\|$\)' "$flips/$side.recipe")
  ops=$(grep -v '^\(#\|from\|$\)' "$flips/$side.recipe" | cut -d' ' -f1 | tr '\n' ' ')
  before=$("$hexdual" info "$out/flip_$side.mesh" --json | grep -o '"hexes": *[0-9][0-9]*' | head -1 | grep -o '[0-9]*$')
  after=$("$hexdual" info "$flips/${side}_to_$to.mesh" --json | grep -o '"hexes": *[0-9][0-9]*' | head -1 | grep -o '[0-9]*$')
  echo "| $side | $to | $steps: $ops| $before -> $after | $same | $valid |" >>"$report"
  "$hexdual" --quiet flip --recipe-of "$side" --steps "$flips/steps_$side"  # each state and its sheet diagrams
done
{
  echo
  echo "The (1,1)-(1,1) flip with the two-quad open-collapse alone (data/flips/two-quad-oc/, 9 steps, no patch OC):"
} >>"$report"
for side in 11a 11b; do
  to=$(other "$side")
  run flip "$out/flip_$side.mesh" --from "$side" --recipe "$root/data/flips/two-quad-oc/$side.recipe" \
    -o "$flips/${side}_to_${to}_two_quad.mesh"
  if "$hexdual" --quiet compare "$flips/${side}_to_${to}_two_quad.mesh" "$out/flip_$to.mesh" --fix-boundary; then
    echo "- $side -> $to in 9 two-quad operations: the other side, with the boundary fixed" >>"$report"
  else
    echo "- $side -> $to in 9 two-quad operations: NOT the other side" >>"$report"
  fi
done
{
  echo
  echo "Inside a 3 x 3 x 3 grid: where the flips occur (hexdual flip --list), the (3,0) flip at the centre and"
  echo "the (0,3) flip back, compared with the grid."
} >>"$report"
run generate grid 3 3 3 -o "$flips/grid.mesh"
"$hexdual" flip "$flips/grid.mesh" --list | tail -1 | tee -a "$report"
run flip "$flips/grid.mesh" --from 30 --at hex@1.5,1.5,1.5 -o "$flips/grid_30.mesh"
run flip "$flips/grid_30.mesh" --from 03 -o "$flips/grid_30_03.mesh"
if "$hexdual" --quiet compare "$flips/grid_30_03.mesh" "$flips/grid.mesh" --fix-boundary; then
  echo "the grid after (3,0) and (0,3): the grid again, with the boundary fixed" | tee -a "$report"
else
  echo "the grid after (3,0) and (0,3): NOT the grid" | tee -a "$report"
fi
{
  echo
  echo "Boundary conditions through a flip: a 3 x 3 x 3 grid with its sides labelled 1-6 (generate --label-sides),"
  echo "the (3,0) flip at a corner hex (its three boundary faces are rebuilt), the labels counted before and after."
} >>"$report"
run generate grid 3 3 3 --label-sides -o "$flips/grid_labelled.mesh"
run flip "$flips/grid_labelled.mesh" --from 30 --at hex@0.5,0.5,0.5 -o "$flips/grid_labelled_30.mesh"
labels_before=$("$hexdual" info "$flips/grid_labelled.mesh" | grep '^labels of quads')
labels_after=$("$hexdual" info "$flips/grid_labelled_30.mesh" | grep '^labels of quads')
echo "- before: $labels_before" | tee -a "$report"
echo "- after:  $labels_after" | tee -a "$report"
echo
cat "$report"
echo
echo "== 6. the pillow of a set of hexes, sheet extraction and sheet dicing"
# The traditional pillow of section 3.2 on a whole set at once: the one hex of the 3x3x3 grid's centre is
# the (3,0) flip above; a 2x2 block on the bottom gets a new sheet that ends on the boundary.
run generate grid 4 4 3 --label-sides -o "$out/pillow_grid.mesh"
run apply "$out/pillow_grid.mesh" -o "$out/pillow_block.vtu" --op "pillow box=1,1,0,3,3,2" --smooth
run apply "$out/pillow_grid.mesh" -o "$out/pillow_block_back.mesh" --op "pillow box=1,1,0,3,3,2" \
  --op "extract-sheet edge@1.125,2,1"
run compare "$out/pillow_block_back.mesh" "$out/pillow_grid.mesh"
run apply "$out/pillow_grid.mesh" -o "$out/pillow_grid_thinner.mesh" --op "extract-sheet edge@0,0,1.5"
run info "$out/pillow_grid_thinner.mesh"
# Dicing refines across a layer: the bottom layer (0 < z < 1) becomes 4, every label kept; the result is
# the 4x4x6 grid up to isomorphism.
run apply "$out/pillow_grid.mesh" -o "$out/pillow_grid_diced.mesh" --op "dice-sheet edge@0,0,0.5 4"
run generate grid 4 4 6 -o "$out/grid_446.mesh"
run compare "$out/pillow_grid_diced.mesh" "$out/grid_446.mesh"
run info "$out/pillow_grid_diced.mesh"
# A graded boundary layer: a boundary pillow of the whole 4x4x4 grid (smoothed), then its new sheet diced
# into three sheets 1 : 2 : 4 thick, the thinnest at the wall (the sheet edge from the boundary vertex
# (2,2,0) to its copy above it; from= names the wall end). Every boundary label stays.
run generate grid 4 4 4 --label-sides -o "$out/layer_grid.mesh"
run apply "$out/layer_grid.mesh" -o "$out/layer_pillowed.mesh" --op "pillow-boundary box=0,0,0,4,4,4" --smooth
run apply "$out/layer_pillowed.mesh" -o "$out/boundary_layer.mesh" --op "dice-sheet edge@2,2,0.24 1,2,4 from=vertex@2,2,0"
run convert "$out/boundary_layer.mesh" "$out/boundary_layer.vtu"
run info "$out/boundary_layer.mesh"

echo "== 7. the same composition from Python (import hexdual)"
echo "\$ PYTHONPATH=build/python python3 examples/pillow_then_shrink.py out/demo/python_pillow.mesh"
PYTHONPATH="$root/build/python" /usr/bin/python3 "$root/examples/pillow_then_shrink.py" "$out/python_pillow.mesh"
echo
echo "Wrote $(find "$out" -type f | wc -l) files to $out (open the .vtu files in ParaView, the .svg in a browser)."
