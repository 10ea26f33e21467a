// Geometry: every hex positively oriented at all 8 corners, and none degenerate.
#include <fmt/format.h>

#include "hexdual/geometry/hex_jacobian.h"
#include "hexdual/geometry/hex_quality.h"
#include "validate_checks.h"

namespace hexdual::validation {

void check_geometry(const HexMesh& mesh, FindingSink& sink) {
  for (HexHandle h : mesh.topology().hexes()) {
    const std::array<Vec3, 8> corners = mesh.hex_corners(h);
    const double jacobian = min_corner_jacobian(corners);
    if (scaled_jacobian(corners).degenerate) {
      sink.report("degenerate-hex", Severity::error, [&](Finding& f) {
        f.hexes = {h};
        f.message = name(h) + " is degenerate (an edge or principal axis of nearly zero length; min corner Jacobian " +
                    fmt::format("{:g}", jacobian) + ")";
      });
    } else if (jacobian <= 0.0) {
      sink.report("inverted-hex", Severity::error, [&](Finding& f) {
        f.hexes = {h};
        f.message = name(h) + " is inverted: min corner Jacobian " + fmt::format("{:g}", jacobian);
      });
    }
  }
}

}  // namespace hexdual::validation
