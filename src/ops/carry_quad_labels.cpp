#include "hexdual/ops/carry_quad_labels.h"

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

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
std::set<QuadHandle> touched_quads(std::span<const Edit> edits) {
  std::set<QuadHandle> quads;
  for (const Edit& edit : edits) {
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

// By quad: how many more hexes it had before the run than it has now (the run detached hexes from it:
// deleted them or replaced it in them, less those it attached).
std::map<QuadHandle, int> hexes_lost(std::span<const Edit> edits) {
  std::map<QuadHandle, int> lost;
  for (const Edit& edit : edits) {
    if (edit.kind == Edit::Kind::delete_hex || edit.kind == Edit::Kind::add_hex)
      for (std::uint32_t q : edit.below) lost[QuadHandle(q)] += edit.kind == Edit::Kind::delete_hex ? 1 : -1;
    if (edit.kind == Edit::Kind::replace_hex_quad) {
      ++lost[QuadHandle(edit.old_quad)];
      --lost[QuadHandle(edit.new_quad)];
    }
  }
  return lost;
}

// A labelled quad the run deleted (that existed before it), and whether its label has gone to a successor.
struct DeletedLabel {
  QuadHandle quad;
  int label = 0;
  VertexKey vertices;
  std::array<Vec3, 4> points;  // where its corners were
  bool was_boundary = false;   // on one hex before the run
  bool carried = false;
};

// A labelled quad the run turned inward; its label may go only to a boundary quad.
struct InwardLabel {
  int label = 0;
  QuadHandle quad;
  bool carried = false;
};

using PointKey = std::array<std::array<double, 3>, 4>;

PointKey point_key(const std::array<Vec3, 4>& points) {
  PointKey key;
  for (int i = 0; i < 4; ++i) key[i] = {points[i].x(), points[i].y(), points[i].z()};
  std::sort(key.begin(), key.end());
  return key;
}

std::array<Vec3, 4> corner_points(const HexMesh& mesh, QuadHandle q) {
  std::array<Vec3, 4> points;
  const auto v = mesh.topology().quad_vertices(q);
  for (int i = 0; i < 4; ++i) points[i] = mesh.position(v[i]);
  return points;
}

// The labelled quads the run deleted, with where their corners were: a corner still alive is where it is
// now (a boundary vertex keeps its place), a deleted one where it was when deleted.
std::vector<DeletedLabel> deleted_labels(const HexMesh& mesh, std::span<const Edit> edits,
                                         const std::map<QuadHandle, int>& hexes_lost) {
  const HexTopology& t = mesh.topology();
  std::set<QuadHandle> created;
  std::map<std::uint32_t, Vec3> deleted_at;
  for (const Edit& edit : edits)
    if (edit.kind == Edit::Kind::delete_vertex) deleted_at[edit.index] = edit.old_position;
  std::vector<DeletedLabel> deleted;
  for (const Edit& edit : edits) {
    if (edit.kind == Edit::Kind::add_quad) created.insert(QuadHandle(edit.index));
    if (edit.kind != Edit::Kind::delete_quad || edit.new_label == 0 || created.contains(QuadHandle(edit.index)))
      continue;
    const auto lost = hexes_lost.find(QuadHandle(edit.index));
    DeletedLabel d{QuadHandle(edit.index), edit.new_label, sorted_key(edit.vertices), {}, lost != hexes_lost.end() && lost->second == 1,
                   false};
    for (int i = 0; i < 4; ++i) {
      const VertexHandle v(edit.vertices[i]);
      const auto gone = deleted_at.find(v.index());
      d.points[i] = t.is_alive(v) || gone == deleted_at.end() ? mesh.position(v) : gone->second;
    }
    deleted.push_back(d);
  }
  return deleted;
}

// Whether a record ends what an earlier carry has to read: a replacement of the whole mesh (the records
// before it name another state's entities, and the replacement carried its labels itself) or a carry.
bool ends_uncarried(const Edit& edit) {
  return edit.kind == Edit::Kind::replace_mesh || edit.kind == Edit::Kind::labels_carried;
}

// The records a carry has to read, oldest first: those after the last replacement or carry, in `log` and,
// while none is found there, before it in the logs of the runs it is nested in (whose records so far all
// come before this run's). A view of `log` when they all are in it, else a copy.
class UncarriedEdits {
 public:
  explicit UncarriedEdits(const EditLog& log) {
    std::vector<std::span<const Edit>> tails;  // innermost first
    for (const EditLog* run = &log; run != nullptr; run = run->enclosing_run()) {
      const std::vector<Edit>& edits = run->edits();
      const auto end = std::find_if(edits.rbegin(), edits.rend(), ends_uncarried);
      tails.emplace_back(end.base(), edits.end());
      if (end != edits.rend()) break;
    }
    const bool one = std::all_of(tails.begin() + 1, tails.end(), [](std::span<const Edit> t) { return t.empty(); });
    if (one) {
      edits_ = tails.front();
      return;
    }
    for (auto tail = tails.rbegin(); tail != tails.rend(); ++tail) copy_.insert(copy_.end(), tail->begin(), tail->end());
    edits_ = copy_;
  }
  [[nodiscard]] std::span<const Edit> edits() const { return edits_; }

 private:
  std::vector<Edit> copy_;
  std::span<const Edit> edits_;
};

}  // namespace

std::vector<int> carry_quad_labels(HexMesh& mesh, const EditLog& log) {
  if (!mesh.has_quad_labels()) return {};
  const UncarriedEdits uncarried(log);
  const std::span<const Edit> edits = uncarried.edits();
  const HexTopology& t = mesh.topology();
  const std::map<QuadHandle, int> detached = hexes_lost(edits);
  std::vector<DeletedLabel> deleted = deleted_labels(mesh, edits, detached);
  const std::set<QuadHandle> touched = touched_quads(edits);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> successions;  // (old quad, new quad), in order
  for (const Edit& edit : edits)
    if (edit.kind == Edit::Kind::succeed_quad) successions.emplace_back(edit.old_quad, edit.new_quad);
  // From here on labels change, which the mesh records in its log: `log` may be that log (an outermost
  // run's), so `edits` is not read again.
  // A quad the run made in place of one it deleted (recorded as its successor) takes that one's label.
  std::unordered_map<std::uint32_t, std::size_t> deleted_at;  // a deleted quad's entry in `deleted`
  for (std::size_t i = 0; i < deleted.size(); ++i) deleted_at.emplace(deleted[i].quad.index(), i);
  // A successor that a later edit of the run replaced in turn (a quad diced twice) hands on to its own.
  std::unordered_map<std::uint32_t, std::uint32_t> successor;
  for (const auto& [old_quad, new_quad] : successions) successor.try_emplace(old_quad, new_quad);
  const auto live_successor = [&](std::uint32_t quad) {
    for (std::size_t step = 0; step <= successor.size() && !t.is_alive(QuadHandle(quad)); ++step) {
      const auto next = successor.find(quad);
      if (next == successor.end()) break;
      quad = next->second;
    }
    return QuadHandle(quad);
  };
  for (const auto& [old_quad, new_quad] : successions) {
    const QuadHandle now = live_successor(new_quad);
    if (!t.is_alive(now)) continue;
    const auto at = deleted_at.find(old_quad);
    if (at == deleted_at.end() || deleted[at->second].carried) continue;
    DeletedLabel& d = deleted[at->second];
    if (mesh.quad_label(now) == 0) mesh.set_quad_label(now, d.label);
    d.carried = true;
  }
  std::vector<int> lost;
  std::map<VertexKey, InwardLabel> inward;
  std::vector<QuadHandle> boundary_targets, interior_targets, outward;
  for (QuadHandle q : touched) {
    if (!t.is_alive(q)) continue;
    const bool boundary = t.num_quad_hexes(q) == 1;
    const auto was = detached.find(q);
    const bool was_interior = was != detached.end() && was->second == 1 && boundary;  // 2 hexes before, 1 now
    if (mesh.quad_label(q) == 0) (boundary ? boundary_targets : interior_targets).push_back(q);
    else if (!boundary) inward.try_emplace(sorted_key(t, q), InwardLabel{mesh.quad_label(q), q, false});
    else if (was_interior) outward.push_back(q);
  }
  // The deleted labelled quads by their vertices and by their corners' points, each list in the order of
  // `deleted` (so that the first match is the one a scan would find), to keep a large edit linear.
  std::map<VertexKey, std::vector<std::size_t>> by_vertices;
  std::map<PointKey, std::vector<std::size_t>> by_points;
  for (std::size_t i = 0; i < deleted.size(); ++i) {
    by_vertices[deleted[i].vertices].push_back(i);
    if (deleted[i].was_boundary) by_points[point_key(deleted[i].points)].push_back(i);
  }
  const auto take_deleted = [&](QuadHandle q, const auto& index, const auto& key, auto matches) {
    const auto found = index.find(key);
    if (found == index.end()) return false;
    for (std::size_t i : found->second) {
      DeletedLabel& d = deleted[i];
      if (!d.carried && matches(d)) {
        mesh.set_quad_label(q, d.label);
        d.carried = true;
        return true;
      }
    }
    return false;
  };
  // Deleted quads on q's vertices that were on the boundary before the run (or not): a boundary quad
  // prefers a boundary predecessor's label, an interior one an interior predecessor's.
  const auto same_vertices = [&](QuadHandle q, bool was_boundary) {
    return take_deleted(q, by_vertices, sorted_key(t, q),
                        [was_boundary](const DeletedLabel& d) { return d.was_boundary == was_boundary; });
  };
  // A labelled interior quad the run turned outward, on the vertices of a labelled boundary quad the run
  // deleted (the inverse of a pillow whose two quads were both labelled): the boundary label wins, the
  // internal surface's is lost.
  for (QuadHandle q : outward) {
    const int internal = mesh.quad_label(q);
    if (same_vertices(q, true)) lost.push_back(internal);
  }
  // A boundary quad takes the label of a deleted quad on the same vertices, else of one turned inward on
  // them, else of a deleted boundary quad at the same 4 points (an open-collapse that merged an interior
  // quad into a boundary one: the survivor has the interior quad's vertices at the boundary quad's points).
  std::vector<QuadHandle> unmatched;
  for (QuadHandle q : boundary_targets) {
    if (same_vertices(q, true) || same_vertices(q, false)) continue;
    if (const auto in = inward.find(sorted_key(t, q)); in != inward.end() && !in->second.carried) {
      mesh.set_quad_label(q, in->second.label);
      mesh.set_quad_label(in->second.quad, 0);
      in->second.carried = true;
      continue;
    }
    unmatched.push_back(q);
  }
  for (QuadHandle q : unmatched)
    (void)take_deleted(q, by_points, point_key(corner_points(mesh, q)), [](const DeletedLabel&) { return true; });
  // An interior quad rebuilt by the run (an internal surface) takes its deleted predecessor's label.
  for (QuadHandle q : interior_targets)
    if (!same_vertices(q, false)) (void)same_vertices(q, true);
  for (const DeletedLabel& d : deleted)
    if (!d.carried) lost.push_back(d.label);
  mesh.record_labels_carried();  // a later carry over the same log (an enclosing run's) starts after this
  return lost;
}

}  // namespace hexdual
