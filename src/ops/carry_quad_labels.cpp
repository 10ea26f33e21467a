#include "hexdual/ops/carry_quad_labels.h"

#include <algorithm>
#include <array>
#include <map>
#include <set>

namespace hexdual {

namespace {

using VertexKey = std::array<std::uint32_t, 4>;

VertexKey sorted_key(const std::array<std::uint32_t, 8>& vertices) {
  VertexKey key{vertices[0], vertices[1], vertices[2], vertices[3]};
  std::sort(key.begin(), key.end());
  return key;
}

VertexKey sorted_key(const HexTopology& t, QuadHandle q) {
  VertexKey key;
  const auto v = t.quad_vertices(q);
  for (int i = 0; i < 4; ++i) key[i] = v[i].index();
  std::sort(key.begin(), key.end());
  return key;
}

// Every quad an edit made, deleted or attached to or detached from a hex.
std::set<QuadHandle> touched_quads(const EditLog& log) {
  std::set<QuadHandle> quads;
  for (const Edit& edit : log.edits()) {
    switch (edit.kind) {
      case Edit::Kind::add_quad:
      case Edit::Kind::delete_quad:
        quads.insert(QuadHandle(edit.index));
        break;
      case Edit::Kind::add_hex:
      case Edit::Kind::delete_hex:
        for (std::uint32_t q : edit.below) quads.insert(QuadHandle(q));
        break;
      case Edit::Kind::replace_hex_quad:
        quads.insert(QuadHandle(edit.old_quad));
        quads.insert(QuadHandle(edit.new_quad));
        break;
      default:
        break;
    }
  }
  return quads;
}

// The labels that may move to a successor at one vertex set: of quads the run deleted (that existed before
// it), and of a quad it turned inward (kept), which gives its label only to a boundary quad.
struct LabelSources {
  std::vector<int> deleted;  // labels not yet given to a successor
  std::size_t deleted_before_run = 0;
  int inward_label = 0;
  QuadHandle inward;
};

}  // namespace

std::size_t carry_quad_labels(HexMesh& mesh, const EditLog& log) {
  if (!mesh.has_quad_labels()) return 0;
  const HexTopology& t = mesh.topology();
  std::set<QuadHandle> created, relabelled;  // in the run: made, or given a label (an inner step's carry)
  std::map<VertexKey, LabelSources> sources;
  for (const Edit& edit : log.edits()) {
    if (edit.kind == Edit::Kind::add_quad) created.insert(QuadHandle(edit.index));
    if (edit.kind == Edit::Kind::set_quad_label && edit.new_label != 0) relabelled.insert(QuadHandle(edit.index));
    if (edit.kind != Edit::Kind::delete_quad || edit.new_label == 0 || t.is_alive(QuadHandle(edit.index))) continue;
    LabelSources& at = sources[sorted_key(edit.vertices)];
    at.deleted.push_back(edit.new_label);
    at.deleted_before_run += !created.contains(QuadHandle(edit.index));
  }
  const std::set<QuadHandle> touched = touched_quads(log);
  std::vector<QuadHandle> boundary_targets, interior_targets;
  for (QuadHandle q : touched) {
    if (!t.is_alive(q)) continue;
    const bool boundary = t.num_quad_hexes(q) == 1;
    if (mesh.quad_label(q) == 0) {
      (boundary ? boundary_targets : interior_targets).push_back(q);
    } else if (!boundary) {
      LabelSources& at = sources[sorted_key(t, q)];
      if (!at.inward.is_valid()) {
        at.inward_label = mesh.quad_label(q);
        at.inward = q;
      }
    }
  }
  // Boundary quads first (from a deleted quad, else from one turned inward), then interior ones (an
  // internal surface rebuilt by the run) from deleted quads only.
  for (QuadHandle q : boundary_targets) {
    const auto at = sources.find(sorted_key(t, q));
    if (at == sources.end()) continue;
    if (!at->second.deleted.empty()) {
      mesh.set_quad_label(q, at->second.deleted.back());
      at->second.deleted.pop_back();
      relabelled.insert(q);
    } else if (at->second.inward.is_valid()) {
      mesh.set_quad_label(q, at->second.inward_label);
      mesh.set_quad_label(at->second.inward, 0);
      at->second.inward = QuadHandle();
    }
  }
  for (QuadHandle q : interior_targets) {
    const auto at = sources.find(sorted_key(t, q));
    if (at == sources.end() || at->second.deleted.empty()) continue;
    mesh.set_quad_label(q, at->second.deleted.back());
    at->second.deleted.pop_back();
    relabelled.insert(q);
  }
  // Lost: labels of quads that existed before the run, were deleted and went to no quad now alive. A label
  // that this carry or an inner step's (of a composed run, a flip) gave on lives on a quad made or
  // relabelled in the run.
  std::map<VertexKey, std::size_t> labelled_made;
  for (QuadHandle q : touched)
    if (t.is_alive(q) && mesh.quad_label(q) != 0 && (created.contains(q) || relabelled.contains(q)))
      ++labelled_made[sorted_key(t, q)];
  std::size_t lost = 0;
  for (const auto& [key, at] : sources) {
    const auto made = labelled_made.find(key);
    const std::size_t successors = made == labelled_made.end() ? 0 : made->second;
    if (at.deleted_before_run > successors) lost += at.deleted_before_run - successors;
  }
  return lost;
}

}  // namespace hexdual
