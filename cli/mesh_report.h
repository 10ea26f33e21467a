// What `info` and `validate` say about a mesh: the reader's findings and the validator's, as text or JSON.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "hexdual/io/mesh_io.h"
#include "hexdual/validate/validate.h"

namespace hexdual::cli {

/// The validator's report with the reader's findings (skipped hexes, shared faces) folded in.
struct MeshReport {
  ValidationReport validation;
  ReadReport read;
  bool valid = false;  ///< the validator says valid and the reader left nothing out
};

[[nodiscard]] MeshReport make_mesh_report(const ReadResult& read);
[[nodiscard]] nlohmann::json findings_json(const std::vector<Finding>& findings);
[[nodiscard]] nlohmann::json mesh_report_json(const MeshReport& report);
/// One line per finding, "severity code: message".
[[nodiscard]] std::string findings_text(const std::vector<Finding>& findings);
/// A short human summary: counts, boundary, topology, quality, findings by code.
[[nodiscard]] std::string mesh_report_text(const MeshReport& report);

}  // namespace hexdual::cli
