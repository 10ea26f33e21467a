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

// A label that may move to the boundary: from a quad that is gone (kept = invalid) or turned inward.
struct LabelSource {
  int label = 0;
  QuadHandle kept;
  bool used = false;  // its label went to a boundary quad
};

}  // namespace

std::size_t carry_quad_labels(HexMesh& mesh, const EditLog& log) {
  if (!mesh.has_quad_labels()) return 0;
  const HexTopology& t = mesh.topology();
  // The label each deleted quad had when it was deleted (the last deletion counts).
  std::map<VertexKey, LabelSource> sources;
  std::map<QuadHandle, VertexKey> deleted;
  for (const Edit& edit : log.edits())
    if (edit.kind == Edit::Kind::delete_quad && edit.new_label != 0 && !t.is_alive(QuadHandle(edit.index))) {
      sources[sorted_key(edit.vertices)] = LabelSource{edit.new_label, QuadHandle(), false};
      deleted[QuadHandle(edit.index)] = sorted_key(edit.vertices);
    }
  const std::set<QuadHandle> touched = touched_quads(log);
  std::vector<QuadHandle> targets;
  for (QuadHandle q : touched) {
    if (!t.is_alive(q)) continue;
    if (t.num_quad_hexes(q) == 1 && mesh.quad_label(q) == 0) targets.push_back(q);
    else if (t.num_quad_hexes(q) == 2 && mesh.quad_label(q) != 0)
      sources.try_emplace(sorted_key(t, q), LabelSource{mesh.quad_label(q), q, false});
  }
  for (QuadHandle q : targets) {
    const auto source = sources.find(sorted_key(t, q));
    if (source == sources.end()) continue;
    mesh.set_quad_label(q, source->second.label);
    if (source->second.kept.is_valid() && !source->second.used) mesh.set_quad_label(source->second.kept, 0);
    source->second.used = true;
  }
  // Lost: the vertex sets of deleted labelled quads that no live quad labels now (a label carried by an
  // inner step of a composed edit, a flip, is on a quad made then and is not lost).
  std::set<VertexKey> labelled_now;
  for (QuadHandle q : touched)
    if (t.is_alive(q) && mesh.quad_label(q) != 0) labelled_now.insert(sorted_key(t, q));
  std::set<VertexKey> lost;
  for (const auto& [quad, key] : deleted)
    if (!labelled_now.contains(key)) lost.insert(key);
  return lost.size();
}

}  // namespace hexdual
