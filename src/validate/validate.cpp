#include "hexdual/validate/validate.h"

#include <algorithm>

#include "finding_sink.h"
#include "validate_checks.h"

namespace hexdual {

std::size_t ValidationReport::count(std::string_view code) const {
  for (const CodeCount& entry : counts)
    if (entry.code == code) return entry.count;
  return 0;
}

namespace {

using namespace validation;

void run_structural_checks(const HexMesh& mesh, const ValidateOptions& options, FindingSink& sink) {
  const HexTopology& topology = mesh.topology();
  const VertexHexIndex index(topology);
  check_dangling(topology, sink);
  check_identical_vertex_sets(topology, sink);
  check_hex_intersections(topology, index, sink);
  check_orientation(topology, sink);
  check_boundary_manifold(topology, sink);
  check_edge_manifold(topology, sink);
  check_vertex_manifold(topology, index, sink);
  if (options.check_geometry) check_geometry(mesh, sink);
}

void report_skipped(FindingSink& sink) {
  sink.report("checks-skipped", Severity::warning, [](Finding& f) {
    f.message = "live entities refer to deleted ones (dead-handle); the checks that walk the mesh and the "
                "statistics beyond entity counts were skipped";
  });
}

}  // namespace

ValidationReport validate(const HexMesh& mesh, const ValidateOptions& options) { return validate(mesh, options, {}); }

ValidationReport validate(const HexMesh& mesh, const ValidateOptions& options,
                          const std::vector<Finding>& earlier_findings) {
  ValidationReport report;
  FindingSink sink(options.max_findings_per_code);
  for (const Finding& finding : earlier_findings) sink.add(finding);
  const bool safe_to_walk = check_incidences(mesh.topology(), sink);
  if (safe_to_walk) {
    run_structural_checks(mesh, options, sink);
    report.statistics = compute_mesh_statistics(mesh, options.check_geometry);
  } else {
    report_skipped(sink);
    report.statistics = compute_entity_counts(mesh);
  }
  report.valid = !sink.has_errors();
  sink.move_into(report);
  return report;
}

}  // namespace hexdual
