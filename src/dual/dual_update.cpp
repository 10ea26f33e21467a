// update_dual: relabel what an edit changed by a local connectivity check (falling back to a walk over the
// touched sheets or chords when a split cannot be ruled out locally); refresh: recompute what is stale and
// renumber canonically.
#include "hexdual/dual/dual_update.h"

#include <algorithm>
#include <deque>
#include <numeric>

#include "dual_extract.h"

namespace hexdual {

using dual_detail::ClassLabels;

namespace {

constexpr std::uint32_t none = ClassLabels::none;
constexpr std::uint32_t listed_without_seed = none - 1;  // a stale id that vanished (its id may come back)

template <class T>
void sort_unique(std::vector<T>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

/// Sheets: edges linked through the quads at them (opposite sides).
struct SheetLinks {
  const HexTopology& t;
  [[nodiscard]] std::uint32_t capacity() const { return t.edge_capacity(); }
  [[nodiscard]] bool in_class(std::uint32_t e) const {
    return t.is_alive(EdgeHandle(e)) && t.edge_valence(EdgeHandle(e)) > 0;
  }
  template <class F>
  void for_each_neighbour(std::uint32_t e, F f) const {
    for (QuadHandle q : t.quads_at_edge(EdgeHandle(e))) {
      const int i = t.local_edge(q, EdgeHandle(e));
      f(t.quad_edges(q)[(i + 2) % 4].index());
    }
  }
};

/// Chords: quads linked through the hexes on them (opposite faces).
struct ChordLinks {
  const HexTopology& t;
  [[nodiscard]] std::uint32_t capacity() const { return t.quad_capacity(); }
  [[nodiscard]] bool in_class(std::uint32_t q) const {
    return t.is_alive(QuadHandle(q)) && t.num_quad_hexes(QuadHandle(q)) > 0;
  }
  template <class F>
  void for_each_neighbour(std::uint32_t q, F f) const {
    for (HexHandle h : t.quad_hexes(QuadHandle(q)))
      if (h.is_valid()) f(t.opposite_quad(h, QuadHandle(q)).index());
  }
};

/// One kind of class (sheets or chords) of a HexDual, and what an edit did to its entities.
template <class Class>
struct ClassState {
  ClassLabels& labels;
  std::vector<Class>& slots;
  std::size_t& live;
  std::vector<std::uint32_t>& stale;
  std::vector<std::uint32_t>& seed_of;  // by id
  std::vector<std::uint32_t>& free_ids;

  void mark_stale(std::uint32_t id, std::uint32_t seed) {
    if (seed_of.size() <= id) seed_of.resize(id + 1, none);
    if (seed_of[id] == none) stale.push_back(id);
    seed_of[id] = seed;
  }
  std::uint32_t new_slot() {
    std::uint32_t id = 0;
    if (!free_ids.empty()) {
      id = free_ids.back();
      free_ids.pop_back();
    } else {
      id = static_cast<std::uint32_t>(slots.size());
      slots.emplace_back();
    }
    slots[id].id = decltype(Class::id)(id);
    ++live;
    return id;
  }
  void kill(std::uint32_t id) {
    if (!slots[id].id.is_valid()) return;
    slots[id] = Class{};
    --live;
    free_ids.push_back(id);
    if (id < seed_of.size() && seed_of[id] != none) seed_of[id] = listed_without_seed;  // stays listed once
  }
};

struct ClassEdit {
  std::vector<std::uint32_t> region;   // live entities whose links may have changed (old or created)
  std::vector<std::uint32_t> created;  // entities that did not exist before (no old label)
  std::vector<std::uint32_t> deleted;  // entities that existed before and are gone
};

/// Union-find over the few nodes of a local check.
class LocalUnionFind {
 public:
  explicit LocalUnionFind(std::size_t size) : parent_(size) { std::iota(parent_.begin(), parent_.end(), 0U); }
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::uint32_t> parent_;
};

/// Relabels after an edit. The local check: the nodes are the region and the entities one link away from
/// it, joined by every link at a region entity, and each class untouched by the edit joins the nodes it
/// labels. A touched class whose nodes all lie in one component has not split (every surviving entity of
/// it reaches one of its region entities without crossing a changed link), so it joins that component too;
/// repeated until nothing changes. If every touched class passes, each component is one class after the
/// edit: it keeps the smallest id among the classes it joined (the others are merged into it, O(1) through
/// their keys), or gets a new id. Otherwise the classes through the region are walked whole. Returns the
/// number of entities walked (0 when the local check sufficed).
template <class Class, class Links>
std::size_t relabel(ClassState<Class>& state, const Links& links, ClassEdit edit) {
  ClassLabels& labels = state.labels;
  if (labels.key_of.size() < links.capacity()) labels.key_of.resize(links.capacity(), none);
  std::vector<std::uint32_t> touched;
  for (std::uint32_t x : edit.deleted) {
    if (const std::uint32_t id = labels.id(x); id != none) touched.push_back(id);
    labels.key_of[x] = none;
  }
  for (std::uint32_t x : edit.created) labels.key_of[x] = none;
  sort_unique(edit.region);
  std::vector<std::uint32_t> region;
  for (std::uint32_t x : edit.region) {
    if (const std::uint32_t id = labels.id(x); id != none) touched.push_back(id);
    if (links.in_class(x)) region.push_back(x);
    else labels.key_of[x] = none;
  }
  sort_unique(touched);
  if (region.empty() && touched.empty()) return 0;

  // The local graph.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::uint32_t x : region) links.for_each_neighbour(x, [&](std::uint32_t y) { pairs.emplace_back(x, y); });
  std::vector<std::uint32_t> nodes = region;
  for (const auto& [x, y] : pairs) nodes.push_back(y);
  sort_unique(nodes);
  const auto node = [&](std::uint32_t x) {
    return static_cast<std::uint32_t>(std::lower_bound(nodes.begin(), nodes.end(), x) - nodes.begin());
  };
  std::vector<std::uint32_t> ids = touched;
  std::vector<std::uint32_t> node_id(nodes.size());
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    node_id[n] = labels.id(nodes[n]);
    if (node_id[n] != none) ids.push_back(node_id[n]);
  }
  sort_unique(ids);
  const auto id_node = [&](std::uint32_t id) {
    return static_cast<std::uint32_t>(nodes.size() + (std::lower_bound(ids.begin(), ids.end(), id) - ids.begin()));
  };
  LocalUnionFind components(nodes.size() + ids.size());
  for (const auto& [x, y] : pairs) components.unite(node(x), node(y));
  const auto is_touched = [&](std::uint32_t id) { return std::binary_search(touched.begin(), touched.end(), id); };
  for (std::size_t n = 0; n < nodes.size(); ++n)
    if (node_id[n] != none && !is_touched(node_id[n])) components.unite(static_cast<std::uint32_t>(n), id_node(node_id[n]));
  std::vector<bool> verified(ids.size(), false);
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      if (verified[i] || !is_touched(ids[i])) continue;
      std::uint32_t root = none;
      bool one = true;
      for (std::size_t n = 0; n < nodes.size() && one; ++n) {
        if (node_id[n] != ids[i]) continue;
        const std::uint32_t r = components.find(static_cast<std::uint32_t>(n));
        one = root == none || r == root;
        root = r;
      }
      if (!one) continue;
      verified[i] = true;
      progress = true;
      if (root != none) components.unite(root, static_cast<std::uint32_t>(nodes.size() + i));
    }
  }
  const bool local = std::all_of(ids.begin(), ids.end(), [&](std::uint32_t id) {
    return !is_touched(id) || verified[static_cast<std::size_t>(id_node(id) - nodes.size())];
  });

  if (local) {
    // Each component: the ids it joined (smallest first) and one node of it.
    std::vector<std::uint32_t> keep(nodes.size() + ids.size(), none);  // by component root: the id kept
    std::vector<std::uint32_t> key_of_id(ids.size(), none);
    for (std::size_t n = 0; n < nodes.size(); ++n)
      if (node_id[n] != none) key_of_id[id_node(node_id[n]) - nodes.size()] = labels.root(labels.key_of[nodes[n]]);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const std::uint32_t idn = static_cast<std::uint32_t>(nodes.size() + i);
      const std::uint32_t root = components.find(idn);
      if (root == idn) continue;  // no node left: the class is gone (below)
      std::uint32_t& kept = keep[root];
      if (kept == none) {
        kept = ids[i];  // ids ascend, so the first is the smallest
        continue;
      }
      labels.parent[key_of_id[i]] = key_of_id[id_node(kept) - nodes.size()];  // merged into the kept one
      state.kill(ids[i]);
    }
    for (std::size_t i = 0; i < ids.size(); ++i)  // touched, and no node left: gone
      if (components.find(static_cast<std::uint32_t>(nodes.size() + i)) == nodes.size() + i) state.kill(ids[i]);
    std::vector<std::uint32_t> key_of_root(nodes.size() + ids.size(), none);
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      const std::uint32_t root = components.find(static_cast<std::uint32_t>(n));
      std::uint32_t& key = key_of_root[root];
      if (key == none) {
        const std::uint32_t id = keep[root] != none ? keep[root] : state.new_slot();
        key = keep[root] != none ? key_of_id[id_node(id) - nodes.size()] : labels.new_key(id);
        state.mark_stale(id, nodes[n]);
      }
      if (labels.key_of[nodes[n]] == none) labels.key_of[nodes[n]] = key;
    }
    return 0;
  }

  // A split could not be ruled out: walk the classes through the region whole, each under a new key.
  const auto first_new_key = static_cast<std::uint32_t>(labels.parent.size());
  const auto visited = [&](std::uint32_t x) { return labels.key_of[x] != none && labels.key_of[x] >= first_new_key; };
  std::vector<std::uint32_t> assigned;  // old ids given to a component
  std::vector<std::uint32_t> seen;      // old ids met
  std::size_t walked = 0;
  std::deque<std::uint32_t> queue;
  for (std::uint32_t seed : region) {
    if (visited(seed)) continue;
    const std::uint32_t key = labels.new_key(none);
    std::vector<std::uint32_t> old_ids;
    queue.push_back(seed);
    if (const std::uint32_t id = labels.id(seed); id != none) old_ids.push_back(id);
    labels.key_of[seed] = key;
    while (!queue.empty()) {
      const std::uint32_t x = queue.front();
      queue.pop_front();
      ++walked;
      links.for_each_neighbour(x, [&](std::uint32_t y) {
        if (visited(y)) return;
        if (const std::uint32_t id = labels.id(y); id != none) old_ids.push_back(id);
        labels.key_of[y] = key;
        queue.push_back(y);
      });
    }
    sort_unique(old_ids);
    std::uint32_t id = none;
    for (std::uint32_t candidate : old_ids)
      if (!std::binary_search(assigned.begin(), assigned.end(), candidate) && state.slots[candidate].id.is_valid()) {
        id = candidate;
        break;
      }
    if (id == none) id = state.new_slot();
    assigned.insert(std::upper_bound(assigned.begin(), assigned.end(), id), id);
    seen.insert(seen.end(), old_ids.begin(), old_ids.end());
    labels.id_of[key] = id;
    state.mark_stale(id, seed);
  }
  seen.insert(seen.end(), touched.begin(), touched.end());
  sort_unique(seen);
  for (std::uint32_t id : seen)
    if (!std::binary_search(assigned.begin(), assigned.end(), id)) state.kill(id);
  return walked;
}

template <class H>
void append_indices(std::vector<std::uint32_t>& out, const std::vector<H>& handles) {
  for (H h : handles) out.push_back(h.index());
}

}  // namespace

class DualUpdater {
 public:
  static DualUpdateReport update(HexDual& dual, const HexTopology& after, const TopologyChange& change,
                                 const DualUpdateHints& hints) {
    DualUpdateReport report;
    // Quads whose set of hexes changed: chord links changed at them, and the facts of their sheets.
    std::vector<QuadHandle> hex_changed(hints.modified_quads);
    hex_changed.insert(hex_changed.end(), change.created_quads.begin(), change.created_quads.end());
    for (const auto* hexes : {&change.created_hexes, &change.modified_hexes})
      for (HexHandle h : *hexes)
        if (after.is_alive(h))
          for (QuadHandle q : after.hex_quads(h)) hex_changed.push_back(q);
    sort_unique(hex_changed);

    ClassEdit sheets;
    append_indices(sheets.region, change.created_edges);
    append_indices(sheets.region, hints.modified_edges);
    for (QuadHandle q : change.created_quads)
      if (after.is_alive(q)) append_indices(sheets.region, std::vector<EdgeHandle>(after.quad_edges(q).begin(), after.quad_edges(q).end()));
    append_indices(sheets.created, change.created_edges);
    append_indices(sheets.deleted, change.deleted_edges);
    ClassEdit chords;
    for (QuadHandle q : hex_changed)
      if (after.is_alive(q)) chords.region.push_back(q.index());
    append_indices(chords.created, change.created_quads);
    append_indices(chords.deleted, change.deleted_quads);

    const bool changed = !sheets.region.empty() || !sheets.deleted.empty() || !chords.region.empty() ||
                         !chords.deleted.empty();
    ClassState<Sheet> sheet_state{dual.sheet_labels_, dual.sheets_, dual.live_sheets_, dual.stale_sheets_,
                                  dual.stale_sheet_seed_, dual.free_sheet_ids_};
    report.edges_walked = relabel(sheet_state, SheetLinks{after}, std::move(sheets));
    ClassState<Chord> chord_state{dual.chord_labels_, dual.chords_, dual.live_chords_, dual.stale_chords_,
                                  dual.stale_chord_seed_, dual.free_chord_ids_};
    report.quads_walked = relabel(chord_state, ChordLinks{after}, std::move(chords));
    // Sheets whose partition did not change can still cross quads that changed hexes (boundary, hexes).
    for (QuadHandle q : hex_changed)
      if (after.is_alive(q))
        for (EdgeHandle e : after.quad_edges(q))
          if (const SheetId s = dual.sheet_of(e); s.is_valid()) sheet_state.mark_stale(s.index(), e.index());
    if (changed) dual.canonical_ = false;
    return report;
  }
};

DualUpdateReport update_dual(HexDual& dual, const HexTopology& after, const TopologyChange& change,
                             const DualUpdateHints& hints) {
  return DualUpdater::update(dual, after, change, hints);
}

namespace {

/// The stale ids still in use, with their seeds; clears the marks.
template <class Class>
std::vector<std::pair<std::uint32_t, std::uint32_t>> take_stale(const std::vector<Class>& slots,
                                                                 std::vector<std::uint32_t>& stale,
                                                                 std::vector<std::uint32_t>& seed_of) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> result;
  for (std::uint32_t id : stale) {
    if (seed_of[id] == none) continue;  // listed twice
    if (seed_of[id] != listed_without_seed && slots[id].id.is_valid()) result.emplace_back(id, seed_of[id]);
    seed_of[id] = none;
  }
  stale.clear();
  return result;
}

/// Compacts `slots` into the order of `key`, and rewrites the labels' ids to match.
template <class Class, class Key>
std::vector<std::uint32_t> renumber(std::vector<Class>& slots, ClassLabels& labels, Key key) {
  std::vector<std::uint32_t> order;
  for (std::uint32_t id = 0; id < slots.size(); ++id)
    if (slots[id].id.is_valid()) order.push_back(id);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
  std::vector<std::uint32_t> new_id(slots.size(), none);
  std::vector<Class> renumbered;
  renumbered.reserve(order.size());
  for (std::uint32_t old : order) {
    new_id[old] = static_cast<std::uint32_t>(renumbered.size());
    Class& c = renumbered.emplace_back(std::move(slots[old]));
    c.id = decltype(c.id)(new_id[old]);
  }
  slots = std::move(renumbered);
  for (std::uint32_t k = 0; k < labels.parent.size(); ++k)
    if (labels.parent[k] == k) labels.id_of[k] = labels.id_of[k] < new_id.size() ? new_id[labels.id_of[k]] : none;
  return new_id;
}

}  // namespace

void HexDual::refresh(const HexTopology& topology) {
  for (const auto& [id, seed] : take_stale(sheets_, stale_sheets_, stale_sheet_seed_)) {
    sheets_[id] = dual_detail::extract_sheet(topology, EdgeHandle(seed));
    sheets_[id].id = SheetId(id);
  }
  chord_min_quad_.resize(chords_.size(), none);
  for (const auto& [id, seed] : take_stale(chords_, stale_chords_, stale_chord_seed_)) {
    chords_[id] = dual_detail::extract_chord(topology, QuadHandle(seed));
    chords_[id].id = ChordId(id);
    chord_min_quad_[id] = std::min_element(chords_[id].quads.begin(), chords_[id].quads.end())->index();
  }
  if (canonical_) return;
  free_sheet_ids_.clear();  // renumbering leaves no unused id
  free_chord_ids_.clear();
  stale_sheet_seed_.clear();
  stale_chord_seed_.clear();
  renumber(sheets_, sheet_labels_, [&](std::uint32_t id) { return sheets_[id].edges.front(); });
  const std::vector<std::uint32_t> min_quad = chord_min_quad_;
  const std::vector<std::uint32_t> new_id = renumber(chords_, chord_labels_, [&](std::uint32_t id) { return min_quad[id]; });
  chord_min_quad_.assign(chords_.size(), none);
  for (std::size_t old = 0; old < new_id.size(); ++old)
    if (new_id[old] != none) chord_min_quad_[new_id[old]] = min_quad[old];
  for (Chord& chord : chords_) {
    const auto sides = topology.quad_edges(chord.quads.front());
    chord.sheets = {sheet_of(sides[0]), sheet_of(sides[1])};
    if (chord.sheets[1] < chord.sheets[0]) std::swap(chord.sheets[0], chord.sheets[1]);
  }
  canonical_ = true;
}

}  // namespace hexdual
