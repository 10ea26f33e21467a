// OpenVolumeMesh .ovm ASCII: vertices, edges, faces and cells stored explicitly, so every state of the kernel
// round-trips exactly (the lossless format). Vertex, quad and hex labels are written as the properties
// `VProp int "label"`, `FProp int "label"` and `CProp int "label"` (when not all 0) and read back; '#' comment lines and other
// properties are read past, the properties reported as skipped.
#pragma once

#include <iosfwd>
#include <string>
#include <string_view>

#include "hexdual/io/mesh_io.h"

namespace hexdual {

/// Parses `text` (a whole file); `source` names it in errors. Throws ParseError.
[[nodiscard]] ReadResult read_ovm(std::string_view text, const std::string& source, const ReadOptions& options = {});
/// Writes `mesh`. Throws UnrepresentableError, before writing anything, for a state the format cannot hold.
void write_ovm(std::ostream& out, const HexMesh& mesh, const WriteOptions& options = {});  // never refuses

}  // namespace hexdual
