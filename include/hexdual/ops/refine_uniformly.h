// refine_uniformly: every hex into parts^3 hexes, by dicing every sheet of the mesh into `parts` sheets
// (ops/dice_sheet.h): the uniform refinement of a convergence study, done through the dual.
//
// The sheets are those of the mesh before the call, each named by one of its edges and diced in turn;
// dicing one sheet keeps the edges of every other (it cuts only its own), so each is still there to dice.
// Every hex is cut once along each of its three directions, so it becomes parts^3 hexes, each quad parts^2
// quads and each edge parts edges, whatever the sheets' shapes (a sheet crossing itself, a one-sided one).
// The new vertices are at the trilinear image of the even grid of each original hex (each dicing places
// them linearly on the edges it cuts, so the composition is trilinear). Labels as dice_sheet carries them.
// The result lists the net change: the entities made and kept, the original ones deleted; replaced_hexes
// pairs each original hex with one of its pieces (so that its element number carries over).
// Preconditions: 2 <= parts <= 10 (at most 1000 pieces of a hex), and the handles the run takes (about
// parts + parts^2 + parts^3 per hex) within the kernel's 2^31; then those of each dicing. All-or-nothing,
// which costs memory: the run's edit log holds every entity it made and deleted until it ends (about 4 to 5 GB
// of peak memory per million hexes of the result), and the slots of the pieces it cut again stay as
// deleted slots (compact() gives them back).
#pragma once

#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/mesh/progress_callback.h"
#include "hexdual/topology/topology_change.h"

namespace hexdual {

/// The most pieces refine_uniformly cuts an edge into.
inline constexpr int max_refine_parts = 10;

/// Refines every hex into parts^3 hexes; `progress` (if set) hears the fraction of the sheets diced.
TopologyChange refine_uniformly(HexMesh& mesh, int parts, const ProgressCallback& progress = {});

}  // namespace hexdual
