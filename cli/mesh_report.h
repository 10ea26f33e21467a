// What `info` and `validate` say about a mesh: the reader's findings and the validator's, as text or JSON.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "hexdual/geometry/quality_summary.h"
#include "hexdual/io/mesh_io.h"
#include "hexdual/validate/validate.h"

namespace hexdual::cli {

/// The validator's report with the reader's findings (skipped hexes, shared faces) folded in.
struct MeshReport {
  ValidationReport validation;
  ReadReport read;
  bool valid = false;  ///< the validator says valid and the reader left nothing out
  /// The summaries of the quality measures, when the caller asked for them (info does, validate does not).
  std::vector<MeasureSummary> quality;
  /// How many vertices, quads (boundary conditions) and hexes (materials) carry each label other than 0.
  std::map<int, std::size_t> vertex_labels, quad_labels, hex_labels;
  std::size_t labelled_interior_quads = 0;  ///< of the labelled quads, those inside (internal surfaces)
};

[[nodiscard]] MeshReport make_mesh_report(const ReadResult& read);
/// Whether a file's numbers say more than the handles do: they are not the handles themselves.
[[nodiscard]] bool numbers_differ_from_handles(const FileNumbers& numbers);
/// The findings as JSON; each also gives the file's numbers ("file_numbers") of the vertices and hexes it
/// names, as `read` numbers them.
[[nodiscard]] nlohmann::json findings_json(const std::vector<Finding>& findings, const ReadReport& read);
[[nodiscard]] nlohmann::json mesh_report_json(const MeshReport& report);
/// One line per finding, "severity code: message", followed by the file's numbers of the hexes and vertices
/// it names when they are not their handles: "(in the file: element 1017; node 9, 12)".
[[nodiscard]] std::string findings_text(const std::vector<Finding>& findings, const ReadReport& read);
/// "labels of named sets: element set STEEL = 1, surface LOAD = 1" (the first few), or "" when none.
[[nodiscard]] std::string named_labels_text(const ReadReport& read);
/// A short human summary: counts, boundary, topology, quality, findings by code.
[[nodiscard]] std::string mesh_report_text(const MeshReport& report);

/// The summary of each measure over the live hexes of the mesh.
[[nodiscard]] std::vector<MeasureSummary> summarize_quality(const HexMesh& mesh, std::span<const HexMeasure> measures);
/// {"NAME": {"min", "max", "mean", "measured", "degenerate", "histogram": {"low", "high", "counts"}}, ...};
/// min, max and mean are null when no hex is measured.
[[nodiscard]] nlohmann::json quality_json(std::span<const MeasureSummary> summaries);
/// A table of the summaries, one line per measure.
[[nodiscard]] std::string quality_table_text(std::span<const MeasureSummary> summaries);
/// The histogram as one line per bin from the first non-empty bin to the last, with a bar.
[[nodiscard]] std::string histogram_text(const MeasureSummary& summary);

}  // namespace hexdual::cli
