// change_from_edit_log: the net TopologyChange and DualUpdateHints of an edit log, in one pass over the log
// and a sort of what it names (O(L log L) for L edits).
#include <algorithm>
#include <stdexcept>
#include <utility>

#include "hexdual/dual/dual_update.h"

namespace hexdual {

namespace {

template <class H>
void sort_unique(std::vector<H>& list) {
  std::sort(list.begin(), list.end());
  list.erase(std::unique(list.begin(), list.end()), list.end());
}

// Net fate of an entity over a log: created (did not exist before), deleted (existed before), or touched.
enum class Fate { created, deleted, created_then_deleted, deleted_then_revived };

// The adds and deletes of one kind of handle, in log order; collect() folds them into each handle's net fate.
class FateTable {
 public:
  void created(std::uint32_t i) { events_.push_back({i, true}); }
  void deleted(std::uint32_t i) { events_.push_back({i, false}); }
  /// Appends the handles by net fate, each list sorted.
  template <class H>
  void collect(std::vector<H>& created, std::vector<H>& deleted, std::vector<H>& modified) {
    std::stable_sort(events_.begin(), events_.end(), [](const Event& a, const Event& b) { return a.index < b.index; });
    for (std::size_t i = 0; i < events_.size();) {
      const std::uint32_t index = events_[i].index;
      bool seen = false;
      Fate fate{};
      for (; i < events_.size() && events_[i].index == index; ++i) {
        if (events_[i].created) fate = seen && fate == Fate::deleted ? Fate::deleted_then_revived : Fate::created;
        else fate = seen && fate == Fate::created ? Fate::created_then_deleted : Fate::deleted;
        seen = true;
      }
      if (fate == Fate::created) created.push_back(H(index));
      if (fate == Fate::deleted) deleted.push_back(H(index));
      if (fate == Fate::deleted_then_revived) modified.push_back(H(index));
    }
  }

 private:
  struct Event {
    std::uint32_t index;
    bool created;
  };
  std::vector<Event> events_;
};

// Appends the handles of `touched` that are in neither sorted list (the survivors).
template <class H>
void append_survivors(std::vector<H>& out, const std::vector<H>& touched, const std::vector<H>& created,
                      const std::vector<H>& deleted) {
  for (H h : touched)
    if (!std::binary_search(created.begin(), created.end(), h) && !std::binary_search(deleted.begin(), deleted.end(), h))
      out.push_back(h);
}

}  // namespace

std::pair<TopologyChange, DualUpdateHints> change_from_edit_log(const EditLog& log) {
  using Kind = Edit::Kind;
  if (log.replaces_mesh())
    throw std::invalid_argument("change_from_edit_log: the log replaces the whole mesh, so it names no change "
                                "between entities of one state");
  FateTable vertices, edges, quads, hexes;
  DualUpdateHints hints;
  std::vector<QuadHandle> touched_quads;
  std::vector<EdgeHandle> touched_edges;
  std::vector<HexHandle> modified_hexes;
  for (const Edit& edit : log.edits()) {
    switch (edit.kind) {
      case Kind::add_vertex: vertices.created(edit.index); break;
      case Kind::delete_vertex: vertices.deleted(edit.index); break;
      case Kind::add_edge: edges.created(edit.index); break;
      case Kind::delete_edge: edges.deleted(edit.index); break;
      case Kind::add_quad:
      case Kind::delete_quad:
        (edit.kind == Kind::add_quad ? quads.created(edit.index) : quads.deleted(edit.index));
        for (int i = 0; i < 4; ++i) touched_edges.emplace_back(edit.below[i]);
        break;
      case Kind::add_hex:
      case Kind::delete_hex:
        (edit.kind == Kind::add_hex ? hexes.created(edit.index) : hexes.deleted(edit.index));
        for (int f = 0; f < 6; ++f) touched_quads.emplace_back(edit.below[f]);
        break;
      case Kind::replace_hex_quad:
        touched_quads.emplace_back(edit.old_quad);
        touched_quads.emplace_back(edit.new_quad);
        modified_hexes.emplace_back(edit.index);
        break;
      case Kind::set_position:
      case Kind::set_vertex_label:
      case Kind::set_hex_label:
      case Kind::set_quad_label:
      case Kind::succeed_quad:
      case Kind::labels_carried:
        break;  // geometry and labels: the dual does not depend on them
      case Kind::replace_mesh:
        break;  // refused above
    }
  }
  TopologyChange change;
  std::vector<VertexHandle> modified_vertices;
  std::vector<EdgeHandle> revived_edges;
  std::vector<QuadHandle> revived_quads;
  vertices.collect(change.created_vertices, change.deleted_vertices, modified_vertices);
  edges.collect(change.created_edges, change.deleted_edges, revived_edges);
  quads.collect(change.created_quads, change.deleted_quads, revived_quads);
  hexes.collect(change.created_hexes, change.deleted_hexes, modified_hexes);
  sort_unique(modified_hexes);
  change.modified_hexes = modified_hexes;
  // Every surviving quad or edge the log touched may have changed one dimension up; listing more is harmless.
  sort_unique(touched_quads);
  sort_unique(touched_edges);
  append_survivors(hints.modified_quads, touched_quads, change.created_quads, change.deleted_quads);
  hints.modified_quads.insert(hints.modified_quads.end(), revived_quads.begin(), revived_quads.end());
  sort_unique(hints.modified_quads);
  append_survivors(hints.modified_edges, touched_edges, change.created_edges, change.deleted_edges);
  hints.modified_edges.insert(hints.modified_edges.end(), revived_edges.begin(), revived_edges.end());
  sort_unique(hints.modified_edges);
  return {change, hints};
}

DualUpdateReport update_dual(HexDual& dual, const HexTopology& after, const EditLog& log) {
  if (log.replaces_mesh()) {
    HexDual rebuilt = HexDual::build(after);  // before the assignment, which cannot fail: all-or-nothing
    dual = std::move(rebuilt);
    return {after.num_edges(), after.num_quads()};  // a rebuild reads everything
  }
  const auto [change, hints] = change_from_edit_log(log);
  return update_dual(dual, after, change, hints);
}

}  // namespace hexdual
