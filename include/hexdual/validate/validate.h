// validate: everything that keeps a hex mesh from being a valid, conformal, positively oriented cell
// complex, as findings, plus its statistics.
//
// The checks, each reporting under its own kebab-case code (all errors unless noted):
//   incidences       dead-handle, edge-repeated-vertex, quad-repeated-vertex, hex-repeated-vertex,
//                    quad-edge-mismatch, hex-face-mismatch, quad-hex-mismatch, upward-incidence-mismatch
//   conformity       dangling-vertex, dangling-edge, dangling-quad (on no edge / quad / hex)
//   cell complex     edges-share-identical-vertices, quads-share-identical-vertices,
//                    hexes-share-identical-vertices, face-on-more-than-two-hexes,
//                    hexes-meet-in-more-than-one-cell
//   orientation      inconsistent-orientation (the two hexes of a quad see its cycle the same way round)
//   geometry         inverted-hex (a corner Jacobian <= 0), degenerate-hex (scaled Jacobian undefined)
//   manifold         boundary-edge-not-on-two-quads, boundary-vertex-not-one-umbrella,
//                    non-manifold-edge, non-manifold-vertex
//   bookkeeping      more-findings-not-listed (info), checks-skipped (warning)
// When a live entity refers to a dead one (dead-handle), the checks that walk the mesh are skipped.
// Every check runs in time linear or n log n in the size of the mesh.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "hexdual/mesh/finding.h"
#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/validate/mesh_statistics.h"

namespace hexdual {

struct ValidateOptions {
  std::size_t max_findings_per_code = 1000;  ///< findings listed per code; the count stays exact
  bool check_geometry = true;                ///< inverted and degenerate hexes, the quality summary
};

/// How often one code was found, and how many of those are listed in the report's findings.
struct CodeCount {
  std::string code;
  Severity severity = Severity::error;
  std::size_t count = 0;
  std::size_t listed = 0;
};

struct ValidationReport {
  std::vector<Finding> findings;  ///< at most max_findings_per_code per code, plus the summaries
  std::vector<CodeCount> counts;  ///< every code found, sorted by code, with exact counts
  MeshStatistics statistics;
  bool valid = false;  ///< no error: a conformal, manifold cell complex with every corner Jacobian positive

  /// Exact number of findings with this code (0 when none).
  [[nodiscard]] std::size_t count(std::string_view code) const;
  [[nodiscard]] bool has(std::string_view code) const { return count(code) > 0; }
};

[[nodiscard]] ValidationReport validate(const HexMesh& mesh, const ValidateOptions& options = {});

/// The same, with findings made earlier (by build_hex_mesh or a reader: hex-repeated-vertex for a hex it
/// left out, face-on-more-than-two-hexes) counted, capped and listed first as the validator's own are;
/// an error among them makes the report invalid.
[[nodiscard]] ValidationReport validate(const HexMesh& mesh, const ValidateOptions& options,
                                        const std::vector<Finding>& earlier_findings);

}  // namespace hexdual
