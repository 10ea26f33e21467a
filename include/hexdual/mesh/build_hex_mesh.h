// build_hex_mesh: the explicit topology of a mesh given as points and hexes by corner lists.
//
// This is the one place that identifies entities by their vertices, as vertex-list file formats require:
// hex faces with the same 4 vertices in the same cycle become one quad, hex edges with the same 2 vertices
// one edge. It runs in time linear in the mesh: what already exists is found in the kernel's own upward
// lists (the quads at a face's first side, the edges at a side's first vertex), a handful of entries each.
// Input it cannot turn into the kernel's states is reported, not guessed at: a hex with a repeated corner is
// left out, and a face already on two hexes gets a quad of its own for each further hex.
#pragma once

#include <array>
#include <string>
#include <cstdint>
#include <vector>

#include "hexdual/mesh/file_numbers.h"
#include "hexdual/mesh/finding.h"
#include "hexdual/mesh/hex_mesh.h"

namespace hexdual {

/// A mesh as vertex-list formats hold it: corner indices are 0-based positions in `points`, in VTK order.
struct HexMeshSource {
  std::vector<Vec3> points;
  std::vector<std::array<std::uint32_t, 8>> hexes;
  std::vector<int> point_labels;  ///< empty, or one per point
  std::vector<int> hex_labels;    ///< empty, or one per hex
  /// Labelled faces (a file's quadrilaterals: boundary conditions, named surfaces), 4 point indices each
  /// in any cyclic order, and one label per face. The builder gives each label to the quad of the mesh on
  /// those 4 vertices (a boundary one when there are several); a face that is no quad of the mesh is
  /// reported and its label dropped. Writers get the labelled quads here, each a boundary quad in the
  /// outward order of its hex's face.
  std::vector<std::array<std::uint32_t, 4>> faces;
  std::vector<int> face_labels;
  /// How the file numbers its points, hexes and faces ("node 9", "element 1017", "quadrilateral 3"), for
  /// findings and for BuildResult's numbers. By default their positions here, from 0.
  FileNumbers point_numbers{"point", 0, {}};
  FileNumbers hex_numbers{"hex", 0, {}};
  FileNumbers face_numbers{"face", 0, {}};
};

struct BuildResult {
  HexMesh mesh;
  std::vector<Finding> findings;  ///< hexes left out, faces on more than two hexes
  FileNumbers vertex_numbers;     ///< the source's number of each vertex handle's point
  FileNumbers hex_numbers;        ///< the source's number of each hex handle's hex (those left out skipped)
};

/// Builds vertices (one per point, same order), edges, quads and hexes (same order, less those left out).
/// Throws std::invalid_argument when a corner index is out of range or a label array has the wrong size.
[[nodiscard]] BuildResult build_hex_mesh(const HexMeshSource& source);
/// The same, moving the points and point labels into the mesh instead of copying them (the readers' way:
/// a million points are 24 MB). `source` is left valid but unspecified.
[[nodiscard]] BuildResult build_hex_mesh(HexMeshSource&& source);

}  // namespace hexdual
