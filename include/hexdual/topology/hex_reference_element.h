// The reference hexahedron: local numbering of a hex's corners, faces and edges.
//
// Corners follow VTK and MEDIT: 0-1-2-3 is the bottom quad, counter-clockwise seen from the top, and
// 4-5-6-7 the top quad above it (corner i+4 above corner i). Faces are numbered as in VTK, each listed
// with an outward normal by the right-hand rule; face f and face f^1 are opposite:
//   0: x- (0,4,7,3)   1: x+ (1,2,6,5)   2: y- (0,1,5,4)   3: y+ (3,7,6,2)   4: z- (0,3,2,1)   5: z+ (4,5,6,7)
#pragma once

#include <array>
#include <cstdint>

namespace hexdual::reference_hex {

inline constexpr int num_corners = 8;
inline constexpr int num_faces = 6;
inline constexpr int num_edges = 12;

/// Where each corner is in the unit cube: x along 0-1, y along 0-3, z along 0-4.
inline constexpr std::array<std::array<int, 3>, 8> unit_corner{
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

/// The axis (0, 1, 2 for x, y, z) along which two corners differ first; -1 for a corner and itself.
[[nodiscard]] constexpr int axis_between(int a, int b) {
  for (int axis = 0; axis < 3; ++axis)
    if (unit_corner[a][axis] != unit_corner[b][axis]) return axis;
  return -1;
}

/// Corners of each face, in cyclic order with the normal pointing out of the hex.
inline constexpr std::array<std::array<int, 4>, 6> face_corners{{
    {0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}}};

/// The two corners of each of the 12 edges: bottom ring, top ring, then the vertical edges.
inline constexpr std::array<std::array<int, 2>, 12> edge_corners{{
    {0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};

/// The three neighbours of each corner along the hex's edges, ordered so that (n0-c, n1-c, n2-c) is a
/// right-handed frame in a positively oriented hex. Used for corner Jacobians.
inline constexpr std::array<std::array<int, 3>, 8> corner_neighbours{{
    {1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}}};

[[nodiscard]] constexpr int opposite_face(int face) { return face ^ 1; }

/// Whether two corners are joined by one of the hex's edges.
[[nodiscard]] constexpr bool corners_adjacent(int a, int b) {
  for (const auto& edge : edge_corners)
    if ((edge[0] == a && edge[1] == b) || (edge[0] == b && edge[1] == a)) return true;
  return false;
}

/// The corners of the hex re-listed so that local face `face` becomes the bottom (z-) face, with the same
/// orientation: corner i of the re-listed hex is corner frame_on_face(face)[i] of the original. Operations
/// use it to work on "the face at the bottom" whatever its local number.
[[nodiscard]] constexpr std::array<int, 8> frame_on_face(int face) {
  const auto& outward = face_corners[face];
  // The bottom cycle, seen from inside the hex, is the outward cycle reversed.
  std::array<int, 8> frame{outward[0], outward[3], outward[2], outward[1], -1, -1, -1, -1};
  for (int i = 0; i < 4; ++i)
    for (int c = 0; c < 8; ++c) {
      const bool on_face = c == outward[0] || c == outward[1] || c == outward[2] || c == outward[3];
      if (!on_face && corners_adjacent(frame[i], c)) frame[4 + i] = c;
    }
  return frame;
}

}  // namespace hexdual::reference_hex
