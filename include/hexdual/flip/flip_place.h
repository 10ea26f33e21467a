// Where a flip's configuration occurs in a mesh.
//
// A place of side S (a side of one of Bern's flips, generate/bern_flip.h) is an embedding of S's hexes into
// the mesh: hex k of S goes to a hex of the mesh, vertex i to a vertex, one to one, preserving every corner
// and every quad S's hexes share. The vertices, edges and quads inside S (not on its boundary) must have no
// hex outside the place, so that replacing the place by the other side changes nothing around it; and the
// other side, put in its place, must meet every hex around in one common face (none, a vertex, or an edge
// or quad of the boundary), so that a cell complex stays one. Places are listed once per set of hexes (the
// symmetries of S give the same place several times).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/mesh/progress_callback.h"

namespace hexdual {

struct FlipPlace {
  std::string side;                    ///< the side matched: "30", "03", ..., "00b"
  std::vector<HexHandle> hexes;        ///< hexes[k]: the mesh hex playing the side's hex k
  std::vector<VertexHandle> vertices;  ///< vertices[i]: the mesh vertex playing the side's vertex i (v(i+1))
};

/// Where the side's hexes occur but the surroundings fail the conditions above, and why (naming the mesh's
/// vertex, edge or hex): so that "does not occur" is not said of a configuration that is there.
struct RefusedFlipPlace {
  FlipPlace place;
  std::string reason;
};

/// Every place of `side` in `mesh` whose hexes include all of `containing`, in the order of their smallest
/// hex handle. Throws std::invalid_argument for an unknown side.
[[nodiscard]] std::vector<FlipPlace> find_flip_places(const HexMesh& mesh, std::string_view side,
                                                      std::span<const HexHandle> containing = {});
struct FlipPlaces {
  std::vector<FlipPlace> places;           ///< as find_flip_places gives them
  std::vector<RefusedFlipPlace> refused;   ///< the sets of hexes it leaves out because no embedding of the
                                           ///< side there has fitting surroundings, in the same order, each
                                           ///< with the reason of one embedding
};
/// find_flip_places, and where the configuration occurs but is refused; in one search. `progress` hears
/// how much of the mesh has been searched (a second or so per side on 10^5 hexes).
[[nodiscard]] FlipPlaces find_flip_places_and_refusals(const HexMesh& mesh, std::string_view side,
                                                       std::span<const HexHandle> containing = {},
                                                       const ProgressCallback& progress = {});

}  // namespace hexdual
