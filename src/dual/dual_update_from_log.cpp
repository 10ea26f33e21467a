#include <algorithm>
#include <map>

#include "hexdual/dual/dual_update.h"

namespace hexdual {

namespace {

// Net fate of an entity over a log: created (did not exist before), deleted (existed before), or touched.
enum class Fate { created, deleted, created_then_deleted, deleted_then_revived };

template <class H>
void push_unique(std::vector<H>& list, H h) {
  if (std::find(list.begin(), list.end(), h) == list.end()) list.push_back(h);
}

// Tracks the net fate of each handle of one kind as the log is read in order.
class FateTable {
 public:
  void created(std::uint32_t i) { fate_[i] = fate_.count(i) && fate_[i] == Fate::deleted ? Fate::deleted_then_revived : Fate::created; }
  void deleted(std::uint32_t i) {
    fate_[i] = fate_.count(i) && (fate_[i] == Fate::created) ? Fate::created_then_deleted : Fate::deleted;
  }
  template <class H>
  void collect(std::vector<H>& created, std::vector<H>& deleted, std::vector<H>& modified) const {
    for (const auto& [i, fate] : fate_) {
      if (fate == Fate::created) created.push_back(H(i));
      if (fate == Fate::deleted) deleted.push_back(H(i));
      if (fate == Fate::deleted_then_revived) modified.push_back(H(i));
    }
  }

 private:
  std::map<std::uint32_t, Fate> fate_;
};

}  // namespace

std::pair<TopologyChange, DualUpdateHints> change_from_edit_log(const EditLog& log) {
  using Kind = Edit::Kind;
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
        for (int i = 0; i < 4; ++i) push_unique(touched_edges, EdgeHandle(edit.below[i]));
        break;
      case Kind::add_hex:
      case Kind::delete_hex:
        (edit.kind == Kind::add_hex ? hexes.created(edit.index) : hexes.deleted(edit.index));
        for (int f = 0; f < 6; ++f) push_unique(touched_quads, QuadHandle(edit.below[f]));
        break;
      case Kind::replace_hex_quad:
        push_unique(touched_quads, QuadHandle(edit.old_quad));
        push_unique(touched_quads, QuadHandle(edit.new_quad));
        push_unique(modified_hexes, HexHandle(edit.index));
        break;
      case Kind::set_position:
      case Kind::set_vertex_label:
      case Kind::set_hex_label:
        break;  // geometry and labels: the dual does not depend on them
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
  change.modified_hexes = modified_hexes;
  // Every surviving quad or edge the log touched may have changed one dimension up; listing more is harmless.
  auto is_in = [](const auto& list, auto h) { return std::find(list.begin(), list.end(), h) != list.end(); };
  for (QuadHandle q : touched_quads)
    if (!is_in(change.created_quads, q) && !is_in(change.deleted_quads, q)) push_unique(hints.modified_quads, q);
  for (QuadHandle q : revived_quads) push_unique(hints.modified_quads, q);
  for (EdgeHandle e : touched_edges)
    if (!is_in(change.created_edges, e) && !is_in(change.deleted_edges, e)) push_unique(hints.modified_edges, e);
  for (EdgeHandle e : revived_edges) push_unique(hints.modified_edges, e);
  return {change, hints};
}

DualUpdateReport update_dual(HexDual& dual, const HexTopology& after, const EditLog& log) {
  const auto [change, hints] = change_from_edit_log(log);
  return update_dual(dual, after, change, hints);
}

}  // namespace hexdual
