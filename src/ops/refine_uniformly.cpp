#include "hexdual/ops/refine_uniformly.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "hexdual/ops/all_or_nothing.h"
#include "hexdual/ops/dice_sheet.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/topology/sheet_edges.h"

namespace hexdual {

namespace {

constexpr const char* op_name = "refine";

// One edge of each sheet, in the order of the edges' ids.
std::vector<EdgeHandle> one_edge_per_sheet(const HexTopology& t) {
  std::vector<char> seen(t.edge_capacity(), 0);
  std::vector<EdgeHandle> representatives;
  for (EdgeHandle e : t.edges()) {
    if (seen[e.index()]) continue;
    representatives.push_back(e);
    for (EdgeHandle member : sheet_edges(t, e)) seen[member.index()] = 1;
  }
  return representatives;
}

// The net effect of a run of changes on entities of one kind: what was made and not deleted again, and
// what existed before and was deleted (a slot can be both: deleted, then handed out again).
template <class H>
class NetEntities {
 public:
  void add(const std::vector<H>& created, const std::vector<H>& deleted) {
    for (H h : deleted)
      if (made_.erase(h.index()) == 0) gone_.push_back(h);
    for (H h : created) made_.emplace(h.index(), order_++);
  }
  [[nodiscard]] std::vector<H> created() const {
    std::vector<std::pair<std::size_t, std::uint32_t>> in_order;
    for (const auto& [index, when] : made_) in_order.emplace_back(when, index);
    std::sort(in_order.begin(), in_order.end());
    std::vector<H> result;
    for (const auto& entry : in_order) result.emplace_back(entry.second);
    return result;
  }
  [[nodiscard]] const std::vector<H>& deleted() const { return gone_; }
  [[nodiscard]] bool made(H h) const { return made_.contains(h.index()); }

 private:
  std::unordered_map<std::uint32_t, std::size_t> made_;  // index -> when made
  std::vector<H> gone_;
  std::size_t order_ = 0;
};

// Successor pairs traced back to the entities before the run: (original, its piece now).
template <class H>
class Successors {
 public:
  void add(const std::vector<std::pair<H, H>>& replaced, const NetEntities<H>& net) {
    for (const auto& [old, now] : replaced) {
      const auto traced = original_of_.find(old.index());
      if (traced != original_of_.end()) {
        const H original = traced->second;
        original_of_.erase(traced);
        original_of_.emplace(now.index(), original);
      } else if (!net.made(old)) {
        original_of_.emplace(now.index(), old);
      }
    }
  }
  [[nodiscard]] std::vector<std::pair<H, H>> pairs() const {
    std::vector<std::pair<H, H>> result;
    for (const auto& [now, original] : original_of_) result.emplace_back(original, H(now));
    std::sort(result.begin(), result.end());
    return result;
  }

 private:
  std::unordered_map<std::uint32_t, H> original_of_;
};

}  // namespace

TopologyChange refine_uniformly(HexMesh& mesh, int parts, const ProgressCallback& progress) {
  if (parts < 2 || parts > max_refine_parts)
    throw OperationError(op_name, "parts-in-range",
                         "the number of pieces of an edge must be 2 to " + std::to_string(max_refine_parts) +
                             ", not " + std::to_string(parts));
  const HexTopology& t = mesh.topology();
  // Each dicing takes new handles for the pieces of what it cuts (the slots it frees stay unused in the
  // run), so a hex uses about K + K^2 + K^3 hex handles and a quad 3 times as many quad handles.
  const std::uint64_t k = static_cast<std::uint64_t>(parts);
  const std::uint64_t per_hex = k + k * k + k * k * k;
  constexpr std::uint64_t limit = std::uint64_t{1} << 31;
  if (t.hex_capacity() + per_hex * t.num_hexes() >= limit || t.quad_capacity() + 3 * per_hex * t.num_quads() >= limit)
    throw OperationError(op_name, "result-fits",
                         std::to_string(t.num_hexes()) + " hexes refined into " + std::to_string(k * k * k) +
                             " each would need more than 2^31 handles");
  return all_or_nothing(mesh, [&] {
    const std::vector<EdgeHandle> sheets = one_edge_per_sheet(t);
    NetEntities<VertexHandle> vertices;
    NetEntities<EdgeHandle> edges;
    NetEntities<QuadHandle> quads;
    NetEntities<HexHandle> hexes;
    Successors<HexHandle> hex_successors;
    Successors<QuadHandle> quad_successors;
    for (std::size_t i = 0; i < sheets.size(); ++i) {
      const TopologyChange c = dice_sheet(mesh, sheets[i], parts);
      vertices.add(c.created_vertices, c.deleted_vertices);
      edges.add(c.created_edges, c.deleted_edges);
      // Successors first: a pair's old entity may be one this run made and this change deletes.
      hex_successors.add(c.replaced_hexes, hexes);
      quad_successors.add(c.replaced_quads, quads);
      quads.add(c.created_quads, c.deleted_quads);
      hexes.add(c.created_hexes, c.deleted_hexes);
      if (progress) progress(static_cast<double>(i + 1) / static_cast<double>(sheets.size()));
    }
    TopologyChange net;
    net.created_vertices = vertices.created();
    net.deleted_vertices = vertices.deleted();
    net.created_edges = edges.created();
    net.deleted_edges = edges.deleted();
    net.created_quads = quads.created();
    net.deleted_quads = quads.deleted();
    net.created_hexes = hexes.created();
    net.deleted_hexes = hexes.deleted();
    net.replaced_hexes = hex_successors.pairs();
    net.replaced_quads = quad_successors.pairs();
    return net;
  });
}

}  // namespace hexdual
