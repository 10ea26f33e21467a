// Orientation: each hex lists its faces with outward normals (reference element order), so the two hexes
// of an interior quad must run through the quad's vertex cycle in opposite directions.
#include "validate_checks.h"

namespace hexdual::validation {

void check_orientation(const HexTopology& topology, FindingSink& sink) {
  for (QuadHandle q : topology.quads()) {
    if (hexes_oriented_alike(topology, q)) continue;
    const auto hexes = topology.quad_hexes(q);
    sink.report("inconsistent-orientation", Severity::error, [&](Finding& f) {
      f.quads = {q};
      f.hexes = {hexes[0], hexes[1]};
      f.message = name(hexes[0]) + " and " + name(hexes[1]) + " both see " + name(q) +
                  " with the same outward normal";
    });
  }
}

}  // namespace hexdual::validation
