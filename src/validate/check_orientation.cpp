// Orientation: each hex lists its faces with outward normals (reference element order), so the two hexes
// of an interior quad must run through the quad's vertex cycle in opposite directions.
#include "hexdual/topology/hex_reference_element.h"
#include "validate_checks.h"

namespace hexdual::validation {

namespace {

/// +1 when h's outward cycle of face q runs the same way as q's own vertex cycle, -1 when it runs back.
int direction_in(const HexTopology& t, HexHandle h, QuadHandle q) {
  const std::array<VertexHandle, 4> outward = hex_face_vertices(t, h, t.local_face(h, q));
  const auto cycle = t.quad_vertices(q);
  for (int i = 0; i < 4; ++i)
    if (cycle[i] == outward[0]) return cycle[(i + 1) % 4] == outward[1] ? 1 : -1;
  return 0;  // not the same vertices: reported by the incidence checks
}

}  // namespace

void check_orientation(const HexTopology& topology, FindingSink& sink) {
  for (QuadHandle q : topology.quads()) {
    const auto hexes = topology.quad_hexes(q);
    if (!hexes[0].is_valid() || !hexes[1].is_valid()) continue;
    const int first = direction_in(topology, hexes[0], q);
    const int second = direction_in(topology, hexes[1], q);
    if (first == 0 || second == 0 || first != second) continue;
    sink.report("inconsistent-orientation", Severity::error, [&](Finding& f) {
      f.quads = {q};
      f.hexes = {hexes[0], hexes[1]};
      f.message = name(hexes[0]) + " and " + name(hexes[1]) + " both see " + name(q) +
                  " with the same outward normal";
    });
  }
}

}  // namespace hexdual::validation
