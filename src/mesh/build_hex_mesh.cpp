#include "hexdual/mesh/build_hex_mesh.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "hexdual/topology/hex_reference_element.h"
#include "hexdual/topology/huge_pages.h"

namespace hexdual {

namespace {

// A table of keys bucketed by their smallest vertex (compressed-row layout), each key unique in its
// bucket and carrying a slot for the handle it gets. Lookups scan one bucket, which holds a handful of keys.
// The keys come from `for_each_key(visit)`, called twice (count, then fill), so no list of all keys is kept.
template <std::size_t N, class Payload>
class VertexBucketedTable {
 public:
  using Rest = std::array<std::uint32_t, N>;  // the key's other vertices, sorted

  template <class ForEachKey>
  VertexBucketedTable(std::size_t num_vertices, const ForEachKey& for_each_key) : offsets_(num_vertices + 1, 0) {
    for_each_key([&](std::uint32_t first, const Rest&) { ++offsets_[first + 1]; });
    for (std::size_t i = 0; i < num_vertices; ++i) offsets_[i + 1] += offsets_[i];
    reserve_with_huge_pages(rests_, offsets_[num_vertices]);
    rests_.resize(offsets_[num_vertices]);
    {
      std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
      for_each_key([&](std::uint32_t first, const Rest& rest) { rests_[fill[first]++] = rest; });
    }
    // Sort and deduplicate each bucket, closing the gaps as we go. Buckets hold a handful of keys: a plain
    // loop beats std::unique and std::copy, which call memcmp and memmove for each bucket.
    std::uint32_t out = 0;
    for (std::size_t v = 0; v < num_vertices; ++v) {
      const std::uint32_t begin = offsets_[v];
      const std::uint32_t end = offsets_[v + 1];
      std::sort(rests_.begin() + begin, rests_.begin() + end);
      offsets_[v] = out;
      for (std::uint32_t i = begin; i < end; ++i)
        if (i == begin || !equal(rests_[i], rests_[i - 1])) rests_[out++] = rests_[i];
    }
    offsets_[num_vertices] = out;
    rests_.resize(out);
    reserve_with_huge_pages(payloads_, out);
    payloads_.assign(out, Payload{});
  }

  Payload& at(std::uint32_t first, const Rest& rest) {
    for (std::uint32_t i = offsets_[first]; i < offsets_[first + 1]; ++i)
      if (equal(rests_[i], rest)) return payloads_[i];
    throw std::logic_error("build_hex_mesh: key missing from its bucket");
  }

  [[nodiscard]] std::size_t size() const { return rests_.size(); }

 private:
  static bool equal(const Rest& a, const Rest& b) {
    for (std::size_t i = 0; i < N; ++i)
      if (a[i] != b[i]) return false;
    return true;
  }

  std::vector<std::uint32_t> offsets_;
  std::vector<Rest> rests_;
  std::vector<Payload> payloads_;
};

// Keys are split three times each (count, fill, look up), tens of millions of times for a big mesh: a
// sorting network for the 2 and 4 vertices of edges and faces instead of std::sort's general loop.
template <std::size_t M>
void sort_key(std::array<std::uint32_t, M>& key) {
  const auto order = [&key](std::size_t i, std::size_t j) {
    if (key[j] < key[i]) std::swap(key[i], key[j]);
  };
  if constexpr (M == 2) {
    order(0, 1);
  } else if constexpr (M == 4) {
    order(0, 1);
    order(2, 3);
    order(0, 2);
    order(1, 3);
    order(1, 2);
  } else {
    std::sort(key.begin(), key.end());
  }
}

template <std::size_t M>
std::pair<std::uint32_t, std::array<std::uint32_t, M - 1>> split_key(std::array<std::uint32_t, M> key) {
  sort_key(key);
  std::array<std::uint32_t, M - 1> rest;
  std::copy(key.begin() + 1, key.end(), rest.begin());
  return {key[0], rest};
}

std::array<std::uint32_t, 2> edge_key(const std::array<std::uint32_t, 8>& hex, int edge) {
  return {hex[reference_hex::edge_corners[edge][0]], hex[reference_hex::edge_corners[edge][1]]};
}

std::array<std::uint32_t, 4> face_key(const std::array<std::uint32_t, 8>& hex, int face) {
  std::array<std::uint32_t, 4> key;
  for (int i = 0; i < 4; ++i) key[i] = hex[reference_hex::face_corners[face][i]];
  return key;
}

// A quad's faces in the face table: up to two quads on the same 4 vertices, each with the code of its
// cycle (see diagonal_code).
struct FaceSlot {
  std::array<QuadHandle, 2> quads;
  std::array<std::uint8_t, 2> cycle{};
};

// Which of the 3 cycles on 4 distinct vertices `key` is, up to rotation and reversal: a cycle is fixed by
// the vertex diagonally opposite the smallest one, and the code is that vertex's place in the sorted rest.
// Comparing codes is same_cycle without reading the quad back from the kernel.
std::uint8_t diagonal_code(const std::array<std::uint32_t, 4>& key, const std::array<std::uint32_t, 3>& rest) {
  int smallest = 0;
  for (int i = 1; i < 4; ++i)
    if (key[i] < key[smallest]) smallest = i;
  const std::uint32_t opposite = key[(smallest + 2) % 4];
  return static_cast<std::uint8_t>(opposite == rest[0] ? 0 : opposite == rest[1] ? 1 : 2);
}

bool has_repeated_corner(const std::array<std::uint32_t, 8>& hex) {
  std::array<std::uint32_t, 8> sorted = hex;
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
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
}

}  // namespace

BuildResult build_hex_mesh(const HexMeshSource& source) {
  check_source(source);
  BuildResult result;
  const std::size_t num_points = source.points.size();

  std::vector<std::size_t> kept;  // file positions of the hexes that are built
  kept.reserve(source.hexes.size());
  for (std::size_t h = 0; h < source.hexes.size(); ++h) {
    if (!has_repeated_corner(source.hexes[h])) {
      kept.push_back(h);
      continue;
    }
    Finding finding;
    finding.severity = Severity::error;
    finding.code = "hex-repeated-vertex";
    finding.message = "hex " + std::to_string(h) + " of the input repeats a corner vertex; it was left out";
    finding.file_elements = {h};
    result.findings.push_back(std::move(finding));
  }

  const auto for_each_edge_key = [&](const auto& visit) {
    for (std::size_t h : kept)
      for (int e = 0; e < 12; ++e) {
        const auto [first, rest] = split_key(edge_key(source.hexes[h], e));
        visit(first, rest);
      }
  };
  const auto for_each_face_key = [&](const auto& visit) {
    for (std::size_t h : kept)
      for (int f = 0; f < 6; ++f) {
        const auto [first, rest] = split_key(face_key(source.hexes[h], f));
        visit(first, rest);
      }
  };
  VertexBucketedTable<1, EdgeHandle> edges(num_points, for_each_edge_key);
  VertexBucketedTable<3, FaceSlot> faces(num_points, for_each_face_key);

  // The kernel is built directly, without the per-entity checks of its add_*: every precondition holds by
  // construction (corners are distinct, a quad is made from a hex face's own cycle and reused only for the
  // same cycle on fewer than 2 hexes).
  HexTopology topology;
  topology.reserve(num_points, edges.size(), faces.size(), kept.size());
  for (std::size_t i = 0; i < num_points; ++i) topology.add_vertex();

  auto vertex = [](std::uint32_t i) { return VertexHandle(i); };
  auto edge_between = [&](std::uint32_t a, std::uint32_t b) {
    const auto [first, rest] = split_key(std::array<std::uint32_t, 2>{a, b});
    EdgeHandle& e = edges.at(first, rest);
    if (!e.is_valid()) e = topology.add_edge_unchecked(vertex(a), vertex(b));
    return e;
  };

  std::vector<int> hex_labels;
  if (!source.hex_labels.empty()) reserve_with_huge_pages(hex_labels, kept.size());
  for (std::size_t h : kept) {
    const auto& corners = source.hexes[h];
    std::array<QuadHandle, 6> quads;
    for (int f = 0; f < 6; ++f) {
      const auto key = face_key(corners, f);
      const auto [first, rest] = split_key(key);
      FaceSlot& made = faces.at(first, rest);
      const std::uint8_t cycle_code = diagonal_code(key, rest);
      // Reuse the quad made for this vertex set if it has the same cycle and room for one more hex.
      QuadHandle quad;
      for (int c = 0; c < 2; ++c)
        if (made.quads[c].is_valid() && made.cycle[c] == cycle_code && topology.num_quad_hexes(made.quads[c]) < 2)
          quad = made.quads[c];
      if (!quad.is_valid()) {
        std::array<VertexHandle, 4> cycle;
        std::array<EdgeHandle, 4> sides;
        for (int i = 0; i < 4; ++i) {
          cycle[i] = vertex(key[i]);
          sides[i] = edge_between(key[i], key[(i + 1) % 4]);
        }
        quad = topology.add_quad_unchecked(cycle, sides);
        if (made.quads[0].is_valid()) {
          Finding finding;
          finding.code = topology.num_quad_hexes(made.quads[0]) == 2 ? "face-on-more-than-two-hexes"
                                                                     : "face-vertex-order-mismatch";
          finding.message = "face " + std::to_string(f) + " of input hex " + std::to_string(h) +
                            (finding.code == "face-on-more-than-two-hexes"
                                 ? " is already shared by two hexes; it got a quad of its own"
                                 : " has the vertices of another hex's face in a different cyclic order");
          finding.file_elements = {h};
          finding.quads = {made.quads[0], quad};
          result.findings.push_back(std::move(finding));
        }
        const int c = made.quads[0].is_valid() ? 1 : 0;
        made.quads[c] = quad;
        made.cycle[c] = cycle_code;
      }
      quads[f] = quad;
    }
    std::array<VertexHandle, 8> hv;
    for (int i = 0; i < 8; ++i) hv[i] = vertex(corners[i]);
    topology.add_hex_unchecked(hv, quads);
    if (!source.hex_labels.empty()) hex_labels.push_back(source.hex_labels[h]);
  }

  std::vector<Vec3> positions;
  reserve_with_huge_pages(positions, num_points);
  positions.assign(source.points.begin(), source.points.end());
  std::vector<int> vertex_labels;
  if (!source.point_labels.empty()) {
    reserve_with_huge_pages(vertex_labels, num_points);
    vertex_labels.assign(source.point_labels.begin(), source.point_labels.end());
  }
  result.mesh = HexMesh::from_parts(std::move(topology), std::move(positions), std::move(vertex_labels),
                                    std::move(hex_labels));
  return result;
}

}  // namespace hexdual
