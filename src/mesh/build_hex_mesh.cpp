#include "hexdual/mesh/build_hex_mesh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "hexdual/topology/hex_reference_element.h"
#include "hexdual/topology/huge_pages.h"

namespace hexdual {

namespace {

std::array<VertexHandle, 4> face_cycle(const std::array<std::uint32_t, 8>& hex, int face) {
  std::array<VertexHandle, 4> cycle;
  for (int i = 0; i < 4; ++i) cycle[i] = VertexHandle(hex[reference_hex::face_corners[face][i]]);
  return cycle;
}

bool has_repeated_corner(const std::array<std::uint32_t, 8>& hex) {
  for (int i = 0; i < 8; ++i)
    for (int j = i + 1; j < 8; ++j)
      if (hex[i] == hex[j]) return true;
  return false;
}

void check_numbers(const FileNumbers& numbers, std::size_t count, const char* what) {
  if (!numbers.numbers.empty() && numbers.numbers.size() != count)
    throw std::invalid_argument(std::string("numbers of ") + what + ": " + std::to_string(numbers.numbers.size()) +
                                " for " + std::to_string(count) + " " + what);
}

void check_source(const HexMeshSource& source) {
  const std::size_t n = source.points.size();
  for (std::size_t h = 0; h < source.hexes.size(); ++h)
    for (std::uint32_t c : source.hexes[h])
      if (c >= n)
        throw std::invalid_argument("hex " + std::to_string(h) + " has corner index " + std::to_string(c) +
                                    ", but there are only " + std::to_string(n) + " points");
  if (!source.point_labels.empty() && source.point_labels.size() != n)
    throw std::invalid_argument("point labels: " + std::to_string(source.point_labels.size()) + " for " +
                                std::to_string(n) + " points");
  if (!source.hex_labels.empty() && source.hex_labels.size() != source.hexes.size())
    throw std::invalid_argument("hex labels: " + std::to_string(source.hex_labels.size()) + " for " +
                                std::to_string(source.hexes.size()) + " hexes");
  check_numbers(source.point_numbers, n, "points");
  check_numbers(source.hex_numbers, source.hexes.size(), "hexes");
  check_numbers(source.face_numbers, source.faces.size(), "faces");
  if (source.face_labels.size() != source.faces.size())
    throw std::invalid_argument("face labels: " + std::to_string(source.face_labels.size()) + " for " +
                                std::to_string(source.faces.size()) + " faces");
  for (std::size_t f = 0; f < source.faces.size(); ++f)
    for (std::uint32_t c : source.faces[f])
      if (c >= n)
        throw std::invalid_argument("face " + std::to_string(f) + " has corner index " + std::to_string(c) +
                                    ", but there are only " + std::to_string(n) + " points");
}

// The quad on the 4 vertices of `face` (any cyclic order), a boundary one first; invalid when none is.
QuadHandle quad_on_vertices(const HexTopology& t, const std::array<std::uint32_t, 4>& face) {
  std::array<VertexHandle, 4> wanted;
  for (int i = 0; i < 4; ++i) wanted[i] = VertexHandle(face[i]);
  std::sort(wanted.begin(), wanted.end());
  QuadHandle found;
  for (EdgeHandle e : t.edges_at_vertex(wanted[0])) {
    for (QuadHandle q : t.quads_at_edge(e)) {
      std::array<VertexHandle, 4> has = t.quad_vertices(q);
      std::sort(has.begin(), has.end());
      if (has != wanted) continue;
      if (t.num_quad_hexes(q) == 1) return q;
      if (!found.is_valid()) found = q;
    }
  }
  return found;
}

// Whether the face's corners run around the quad's cycle, one way or the other.
bool follows_cycle(const HexTopology& t, QuadHandle q, const std::array<std::uint32_t, 4>& face) {
  const auto cycle = t.quad_vertices(q);
  const auto start = static_cast<int>(std::find(cycle.begin(), cycle.end(), VertexHandle(face[0])) - cycle.begin());
  bool forward = true, backward = true;
  for (int i = 1; i < 4; ++i) {
    forward = forward && cycle[(start + i) % 4] == VertexHandle(face[i]);
    backward = backward && cycle[(start + 4 - i) % 4] == VertexHandle(face[i]);
  }
  return forward || backward;
}

// Gives each labelled face's label to its quad; reports the faces that are no quad of the mesh, that name
// its corners out of order, or that label a quad another face labelled otherwise.
class FaceLabeller {
 public:
  FaceLabeller(HexMesh& mesh, const HexMeshSource& source, std::vector<Finding>& findings)
      : mesh_(mesh), source_(source), findings_(findings) {}

  void run() {
    for (std::size_t f = 0; f < source_.faces.size(); ++f) {
      if (source_.face_labels[f] == 0) continue;
      const QuadHandle q = quad_on_vertices(mesh_.topology(), source_.faces[f]);
      if (!q.is_valid()) {
        report(f, "face-not-on-mesh", "is no quad of a hex; its label was dropped", not_on_mesh_);
        continue;
      }
      if (!follows_cycle(mesh_.topology(), q, source_.faces[f]))
        report(f, "face-vertex-order", "lists its corners in an order that does not go around its quad; labelled "
                                       "anyway", out_of_order_);
      const auto [first, fresh] = labelled_by_.try_emplace(q.index(), f);
      if (!fresh && source_.face_labels[first->second] != source_.face_labels[f])
        report(f, "face-labelled-twice",
               "labels the same quad as " + name(first->second) + " (label " +
                   std::to_string(source_.face_labels[first->second]) + "); the later label is kept",
               twice_);
      mesh_.set_quad_label(q, source_.face_labels[f]);
    }
    summarise("face-not-on-mesh", "are no quad of a hex; their labels were dropped", not_on_mesh_);
    summarise("face-vertex-order", "list their corners out of order", out_of_order_);
    summarise("face-labelled-twice", "label a quad labelled otherwise by another face", twice_);
  }

 private:
  static constexpr std::size_t listed = 20;  // a file of bad faces need not give a finding each

  [[nodiscard]] std::string name(std::size_t f) const { return source_.face_numbers.name(f); }

  void report(std::size_t f, const char* code, const std::string& what, std::size_t& count) {
    if (++count > listed) return;
    Finding finding;
    finding.severity = Severity::warning;
    finding.code = code;
    finding.message = name(f) + " of the input (label " + std::to_string(source_.face_labels[f]) + ") " + what;
    finding.file_elements = {source_.face_numbers.number(f)};
    findings_.push_back(std::move(finding));
  }

  void summarise(const char* code, const std::string& what, std::size_t count) {
    if (count <= listed) return;
    Finding finding;
    finding.severity = Severity::warning;
    finding.code = code;
    finding.message = std::to_string(count - listed) + " more faces of the input " + what;
    findings_.push_back(std::move(finding));
  }

  HexMesh& mesh_;
  const HexMeshSource& source_;
  std::vector<Finding>& findings_;
  std::unordered_map<std::uint32_t, std::size_t> labelled_by_;  // quad -> the face that labelled it
  std::size_t not_on_mesh_ = 0, out_of_order_ = 0, twice_ = 0;
};

// The hexes with a repeated corner, by file position, each with its finding.
std::vector<std::size_t> hexes_left_out(const HexMeshSource& source, std::vector<Finding>& findings) {
  std::vector<std::size_t> left_out;
  for (std::size_t h = 0; h < source.hexes.size(); ++h) {
    if (!has_repeated_corner(source.hexes[h])) continue;
    left_out.push_back(h);
    Finding finding;
    finding.severity = Severity::error;
    finding.code = "hex-repeated-vertex";
    finding.message = source.hex_numbers.name(h) + " of the input repeats a corner vertex; it was left out";
    finding.file_elements = {source.hex_numbers.number(h)};
    findings.push_back(std::move(finding));
  }
  return left_out;
}

// Room for the edges and quads of a mesh of `hexes` hexes shaped like a cube, n^3 hexes, which has
// 3n^3 + 6n^2 + 3n edges and 3n^3 + 3n^2 quads; other shapes have more per hex and grow the arrays.
std::pair<std::size_t, std::size_t> expected_edges_and_quads(std::size_t hexes) {
  const auto n = static_cast<std::size_t>(std::ceil(std::cbrt(static_cast<double>(hexes))));
  return {3 * hexes + 6 * n * n + 3 * n + 12, 3 * hexes + 3 * n * n + 6};
}

// Builds the kernel hex by hex, finding each face's quad and each side's edge in the kernel's own upward
// lists (the edges at a vertex, the quads at an edge), so no table of all faces or edges is kept.
class KernelBuilder {
 public:
  KernelBuilder(HexTopology& topology, const FileNumbers& hex_numbers, std::vector<Finding>& findings)
      : t_(topology), hex_numbers_(hex_numbers), findings_(findings) {}

  // Face f of input hex h: the quad made for the same cycle when it has room for one more hex, else a new
  // quad (with a finding when another quad is on the same 4 vertices).
  QuadHandle quad_for(const std::array<VertexHandle, 4>& cycle, std::size_t h, int f) {
    // A quad with this cycle has all 4 of its sides, side 0 included, so one list holds every candidate.
    std::array<EdgeHandle, 4> sides{t_.find_edge(cycle[0], cycle[1]), {}, {}, {}};
    QuadHandle reusable;
    QuadHandle first_on_vertices;  // the oldest quad on the same 4 vertices, whatever its cycle
    const auto note_same_vertices = [&](QuadHandle q) {
      if (!first_on_vertices.is_valid() || q < first_on_vertices) first_on_vertices = q;
    };
    if (sides[0].is_valid()) {
      const QuadsAtEdge at = t_.quads_at_edge(sides[0]);
      for (auto it = at.begin(); it != at.end(); ++it) {
        // q has this side at it.side(): it is on the same 4 vertices when its opposite side joins
        // cycle[2] and cycle[3], and in the same cycle when its next side joins cycle[1] and cycle[2] or
        // cycle[3] and cycle[0] (not a diagonal).
        const QuadHandle q = *it;
        if (!joins(side_of(q, it.side() + 2), cycle[2], cycle[3])) continue;
        note_same_vertices(q);
        const auto next = side_of(q, it.side() + 1);
        const bool same_cycle = joins(next, cycle[1], cycle[2]) || joins(next, cycle[3], cycle[0]);
        if (same_cycle && t_.num_quad_hexes(q) < 2 && (!reusable.is_valid() || reusable < q)) reusable = q;
      }
      if (reusable.is_valid()) return reusable;
    }
    // Of the other two cycles on these 4 vertices, each has side 0 or side 3 of this one.
    sides[3] = t_.find_edge(cycle[3], cycle[0]);
    if (sides[3].is_valid()) {
      const QuadsAtEdge at = t_.quads_at_edge(sides[3]);
      for (auto it = at.begin(); it != at.end(); ++it)
        if (joins(side_of(*it, it.side() + 2), cycle[1], cycle[2])) note_same_vertices(*it);
    }
    for (int i = 0; i < 4; ++i) {
      if (i == 1 || i == 2) sides[i] = t_.find_edge(cycle[i], cycle[i + 1]);
      if (!sides[i].is_valid()) sides[i] = t_.add_edge_unchecked(cycle[i], cycle[(i + 1) % 4]);
    }
    const QuadHandle quad = t_.add_quad_unchecked(cycle, sides);
    if (first_on_vertices.is_valid()) report_second_quad(first_on_vertices, quad, h, f);
    return quad;
  }

 private:
  // The ends of side i (mod 4) of quad q.
  [[nodiscard]] std::array<VertexHandle, 2> side_of(QuadHandle q, std::uint32_t i) const {
    return t_.edge_vertices(t_.quad_edges(q)[i % 4]);
  }

  static bool joins(const std::array<VertexHandle, 2>& ends, VertexHandle a, VertexHandle b) {
    return (ends[0] == a && ends[1] == b) || (ends[0] == b && ends[1] == a);
  }

  void report_second_quad(QuadHandle first, QuadHandle quad, std::size_t h, int f) {
    Finding finding;
    const bool full = t_.num_quad_hexes(first) == 2;
    finding.code = full ? "face-on-more-than-two-hexes" : "face-vertex-order-mismatch";
    finding.message = "face " + std::to_string(f) + " of input " + hex_numbers_.name(h) +
                      (full ? " is already shared by two hexes; it got a quad of its own"
                            : " has the vertices of another hex's face in a different cyclic order");
    finding.file_elements = {hex_numbers_.number(h)};
    finding.quads = {first, quad};
    findings_.push_back(std::move(finding));
  }

  HexTopology& t_;
  const FileNumbers& hex_numbers_;
  std::vector<Finding>& findings_;
};

// The build; the points, point labels and numbers are moved out of `movable` when it is given (it is then
// `source`).
BuildResult build(const HexMeshSource& source, HexMeshSource* movable) {
  check_source(source);
  BuildResult result;
  const std::size_t num_points = source.points.size();
  const std::vector<std::size_t> left_out = hexes_left_out(source, result.findings);
  const std::size_t num_kept = source.hexes.size() - left_out.size();

  // The kernel is built directly, without the per-entity checks of its add_*: every precondition holds by
  // construction (corners are distinct, a quad is made from a hex face's own cycle and reused only for the
  // same cycle on fewer than 2 hexes, an edge only made where none joins its vertices).
  HexTopology topology;
  const auto [edges, quads] = expected_edges_and_quads(num_kept);
  topology.reserve(num_points, edges, quads, num_kept);
  for (std::size_t i = 0; i < num_points; ++i) topology.add_vertex();
  KernelBuilder builder(topology, source.hex_numbers, result.findings);

  std::vector<int> hex_labels;
  if (!source.hex_labels.empty()) reserve_with_huge_pages(hex_labels, num_kept);
  auto next_left_out = left_out.begin();
  for (std::size_t h = 0; h < source.hexes.size(); ++h) {
    if (next_left_out != left_out.end() && *next_left_out == h) {
      ++next_left_out;
      continue;
    }
    const auto& corners = source.hexes[h];
    std::array<QuadHandle, 6> hex_quads;
    for (int f = 0; f < 6; ++f) hex_quads[f] = builder.quad_for(face_cycle(corners, f), h, f);
    std::array<VertexHandle, 8> hv;
    for (int i = 0; i < 8; ++i) hv[i] = VertexHandle(corners[i]);
    topology.add_hex_unchecked(hv, hex_quads);
    if (!source.hex_labels.empty()) hex_labels.push_back(source.hex_labels[h]);
  }

  std::vector<Vec3> positions;
  std::vector<int> vertex_labels;
  if (movable != nullptr) {
    positions = std::move(movable->points);
    vertex_labels = std::move(movable->point_labels);
  } else {
    reserve_with_huge_pages(positions, num_points);
    positions.assign(source.points.begin(), source.points.end());
    if (!source.point_labels.empty()) {
      reserve_with_huge_pages(vertex_labels, num_points);
      vertex_labels.assign(source.point_labels.begin(), source.point_labels.end());
    }
  }
  result.mesh = HexMesh::from_parts(std::move(topology), std::move(positions), std::move(vertex_labels),
                                    std::move(hex_labels));
  FaceLabeller(result.mesh, source, result.findings).run();
  if (movable != nullptr && left_out.empty()) {
    result.vertex_numbers = std::move(movable->point_numbers);
    result.hex_numbers = std::move(movable->hex_numbers);
  } else {
    result.vertex_numbers = source.point_numbers;
    result.hex_numbers = without(source.hex_numbers, source.hexes.size(), left_out);
  }
  result.vertex_numbers = without_a_list_if_consecutive(std::move(result.vertex_numbers), result.mesh.topology().num_vertices());
  result.hex_numbers = without_a_list_if_consecutive(std::move(result.hex_numbers), result.mesh.topology().num_hexes());
  return result;
}

}  // namespace

BuildResult build_hex_mesh(const HexMeshSource& source) { return build(source, nullptr); }

BuildResult build_hex_mesh(HexMeshSource&& source) { return build(source, &source); }

}  // namespace hexdual
