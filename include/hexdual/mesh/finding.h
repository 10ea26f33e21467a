// Finding: one thing wrong with (or worth knowing about) a mesh, with the entities involved.
//
// Readers, builders and the validator all report in this one shape, so that a CLI can print and a test can
// assert them uniformly. A finding names the entities by handle and, where it is about an element of an
// input file that may not have become an entity, by the file's own number of it (see FileNumbers).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hexdual/topology/handles.h"

namespace hexdual {

enum class Severity { info, warning, error };

[[nodiscard]] constexpr const char* to_string(Severity s) {
  switch (s) {
    case Severity::info: return "info";
    case Severity::warning: return "warning";
    case Severity::error: return "error";
  }
  return "?";
}

struct Finding {
  Severity severity = Severity::error;
  std::string code;     ///< a stable, kebab-case identifier, e.g. "quad-on-three-hexes"
  std::string message;  ///< one line for a person, naming the entities
  std::vector<VertexHandle> vertices;
  std::vector<EdgeHandle> edges;
  std::vector<QuadHandle> quads;
  std::vector<HexHandle> hexes;
  std::vector<std::uint64_t> file_elements;  ///< the input file's numbers of the elements involved, if any
};

[[nodiscard]] inline bool has_errors(const std::vector<Finding>& findings) {
  for (const Finding& f : findings)
    if (f.severity == Severity::error) return true;
  return false;
}

}  // namespace hexdual
