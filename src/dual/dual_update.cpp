// update_dual: relabel what an edit changed by a local connectivity check, and where that cannot rule out a
// split, a search outwards from the pieces that stops once at most one is still growing; refresh:
// recompute what is stale and renumber canonically.
#include "hexdual/dual/dual_update.h"

#include <algorithm>
#include <memory>
#include <unordered_map>

#include "../validate/union_find.h"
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

/// The graph of one update: the entities explored so far (the region, the entities one link away, and what
/// the search for connections walked), a node per class met, and a union-find over both. An explored entity
/// is expanded once all its links are in the union-find; the region is expanded from the start. A class is
/// resolved once it is known which component its unexplored entities join.
template <class Links>
class UpdateGraph {
 public:
  UpdateGraph(const ClassLabels& labels, const Links& links, const std::vector<std::uint32_t>& touched)
      : labels_(labels), links_(links), touched_(touched) {}

  /// Elements of the union-find: the entities' nodes and the classes' nodes, by index.
  [[nodiscard]] std::uint32_t size() const { return static_cast<std::uint32_t>(entity_.size()); }
  [[nodiscard]] bool is_entity(std::uint32_t n) const { return entity_[n] != none; }
  [[nodiscard]] std::uint32_t entity(std::uint32_t n) const { return entity_[n]; }
  [[nodiscard]] std::uint32_t old_id(std::uint32_t n) const { return old_id_[n]; }
  [[nodiscard]] bool expanded(std::uint32_t n) const { return expanded_[n] != 0; }
  [[nodiscard]] bool is_touched(std::uint32_t id) const { return std::binary_search(touched_.begin(), touched_.end(), id); }
  std::uint32_t find(std::uint32_t n) { return sets_.find(n); }
  std::uint32_t find_class(std::uint32_t id) { return sets_.find(class_node(id)); }
  void unite(std::uint32_t a, std::uint32_t b) { sets_.unite(a, b); }
  /// Open: explored, not expanded, of a touched class: the unexplored rest of its class may hang on it.
  [[nodiscard]] bool is_open(std::uint32_t n) const { return !expanded(n) && old_id_[n] != none && is_touched(old_id_[n]); }

  /// The node of entity x, added if new. An untouched class lost nothing, so its node joins its class's.
  std::uint32_t add(std::uint32_t x) {
    const auto [it, inserted] = node_of_.try_emplace(x, static_cast<std::uint32_t>(sets_.size()));
    if (!inserted) return it->second;
    const std::uint32_t n = sets_.add();
    entity_.push_back(x);
    old_id_.push_back(labels_.id(x));
    expanded_.push_back(0);
    if (old_id_[n] != none) {
      const std::uint32_t c = class_node(old_id_[n]);
      if (class_key_[old_id_[n]] == none) class_key_[old_id_[n]] = labels_.root(labels_.key_of[x]);
      if (!is_touched(old_id_[n])) sets_.unite(n, c);
    }
    return n;
  }
  [[nodiscard]] bool has(std::uint32_t x) const { return node_of_.contains(x); }
  /// Calls f(y) for every entity y linked to node n, and marks n expanded (the caller unites them).
  template <class F>
  void expand(std::uint32_t n, F f) {
    expanded_[n] = 1;
    links_.for_each_neighbour(entity_[n], f);
  }
  void expand(std::uint32_t n) {
    expand(n, [&](std::uint32_t y) { sets_.unite(n, add(y)); });
  }
  /// The classes met, and for each the root of a key that labelled it before the update.
  [[nodiscard]] const std::unordered_map<std::uint32_t, std::uint32_t>& class_keys() const { return class_key_; }
  std::uint32_t class_node(std::uint32_t id) {
    const auto [it, inserted] = class_uf_.try_emplace(id, none);
    if (inserted) {
      it->second = sets_.add();
      entity_.push_back(none);
      old_id_.push_back(none);
      expanded_.push_back(1);  // never open
      class_key_.emplace(id, none);
    }
    return it->second;
  }

 private:
  const ClassLabels& labels_;
  const Links& links_;
  const std::vector<std::uint32_t>& touched_;
  validation::UnionFind sets_;
  std::unordered_map<std::uint32_t, std::uint32_t> node_of_;    // entity -> node
  std::unordered_map<std::uint32_t, std::uint32_t> class_uf_;   // class id -> its element in sets_
  std::unordered_map<std::uint32_t, std::uint32_t> class_key_;  // class id -> root key before the update
  std::vector<std::uint32_t> entity_;  // by element of sets_ (none for a class's element)
  std::vector<std::uint32_t> old_id_;
  std::vector<char> expanded_;
};

/// Resolves the touched class `id` whose open nodes lie in more than one component by searching outwards
/// from all of those components in turn, one node each, until at most one of them has open nodes left:
/// components whose searches meet join, and a component whose search runs dry is complete. The cost is
/// about (number of components) x (all but the largest), never the whole class unless it really split
/// into pieces of comparable size. Returns the number of nodes expanded.
template <class Links>
std::size_t race(UpdateGraph<Links>& graph, std::uint32_t id) {
  struct Front {
    std::vector<std::uint32_t> queue;
    std::size_t head = 0;
    bool alive = true;
    [[nodiscard]] bool pending() const { return alive && head < queue.size(); }
  };
  std::vector<Front> fronts;
  std::unordered_map<std::uint32_t, std::uint32_t> front_of;  // component root -> front
  for (std::uint32_t n = 0; n < graph.size(); ++n) {
    if (!graph.is_open(n) || graph.old_id(n) != id) continue;
    const auto [it, inserted] = front_of.try_emplace(graph.find(n), static_cast<std::uint32_t>(fronts.size()));
    if (inserted) fronts.emplace_back();
    fronts[it->second].queue.push_back(n);
  }
  // Joins the components of a and b, and their fronts (the smaller queue into the larger).
  const auto join = [&](std::uint32_t a, std::uint32_t b) {
    const std::uint32_t ra = graph.find(a), rb = graph.find(b);
    if (ra == rb) return;
    const auto fa = front_of.find(ra), fb = front_of.find(rb);
    std::uint32_t front = none;
    if (fa != front_of.end() && fb != front_of.end()) {
      Front* big = &fronts[fa->second];
      Front* small = &fronts[fb->second];
      front = fa->second;
      if (big->queue.size() - big->head < small->queue.size() - small->head) {
        std::swap(big, small);
        front = fb->second;
      }
      big->queue.insert(big->queue.end(), small->queue.begin() + static_cast<std::ptrdiff_t>(small->head), small->queue.end());
      small->alive = false;
    } else if (fa != front_of.end()) {
      front = fa->second;
    } else if (fb != front_of.end()) {
      front = fb->second;
    }
    front_of.erase(ra);
    front_of.erase(rb);
    graph.unite(ra, rb);
    if (front != none) front_of[graph.find(ra)] = front;
  };
  std::size_t expanded = 0;
  const auto pending = [&] {
    return std::count_if(fronts.begin(), fronts.end(), [](const Front& f) { return f.pending(); });
  };
  while (pending() > 1) {
    for (std::size_t f = 0; f < fronts.size(); ++f) {
      if (!fronts[f].pending()) continue;
      const std::uint32_t n = fronts[f].queue[fronts[f].head++];
      if (graph.expanded(n)) continue;
      ++expanded;
      // The links one by one, so that fronts meeting through n join before n's new neighbours are queued.
      graph.expand(n, [&](std::uint32_t y) {
        const bool fresh = !graph.has(y);
        const std::uint32_t m = graph.add(y);
        join(n, m);
        if (fresh && graph.is_open(m) && graph.old_id(m) == id)
          if (const auto it = front_of.find(graph.find(n)); it != front_of.end()) fronts[it->second].queue.push_back(m);
      });
    }
  }
  return expanded;
}

/// Relabels after an edit (see dual_update.h for the argument). The graph starts as the region, expanded,
/// and the entities one link away. A touched class is resolved when its open nodes lie in one component
/// (its unexplored rest hangs on them, along links the edit did not change, so it joins that component) or
/// when it has none; a resolved class's node joins that component, which can resolve others. A class left
/// unresolved may have split: race() searches outwards until it is resolved. Then each component is one
/// class after the edit. A component that holds class nodes keeps the smallest of their ids and the key of
/// that class (the others are merged into it, O(1) through their keys: their unexplored entities follow);
/// a component without any (all its entities explored) gets a fresh key and an unused id it met, or a new
/// one. Explored entities take their component's key. Returns the number of nodes the races expanded.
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

  UpdateGraph<Links> graph(labels, links, touched);
  std::vector<std::uint32_t> region_nodes;
  for (std::uint32_t x : region) region_nodes.push_back(graph.add(x));
  for (std::uint32_t n : region_nodes) graph.expand(n);
  // An unlabelled entity that is not in the region should not occur (it would be created, or have changed
  // links); if one does, its links are read too, so that nothing rests on its missing label.
  for (std::uint32_t n = 0; n < graph.size(); ++n)
    if (graph.is_entity(n) && !graph.expanded(n) && graph.old_id(n) == none) graph.expand(n);

  std::size_t walked = 0;
  std::vector<std::uint32_t> unresolved = touched;
  // Resolves what the components show; true when every touched class is resolved.
  const auto settle = [&] {
    for (bool progress = true; progress;) {
      progress = false;
      for (auto it = unresolved.begin(); it != unresolved.end();) {
        std::uint32_t root = none;
        bool one = true;
        for (std::uint32_t n = 0; n < graph.size() && one; ++n) {
          if (graph.old_id(n) != *it || !graph.is_open(n)) continue;
          const std::uint32_t r = graph.find(n);
          one = root == none || r == root;
          root = r;
        }
        if (!one) {
          ++it;
          continue;
        }
        if (root != none) graph.unite(root, graph.class_node(*it));
        it = unresolved.erase(it);
        progress = true;
      }
    }
    return unresolved.empty();
  };
  while (!settle()) {
    const std::uint32_t id = unresolved.front();
    walked += race(graph, id);
    // race() leaves at most one component with open nodes of `id`; were it otherwise, walk them all.
    for (bool more = true; more;) {
      more = false;
      std::uint32_t root = none;
      for (std::uint32_t n = 0; n < graph.size() && !more; ++n)
        if (graph.is_open(n) && graph.old_id(n) == id) {
          more = root != none && graph.find(n) != root;
          root = graph.find(n);
        }
      if (!more) break;
      for (std::uint32_t n = 0; n < graph.size(); ++n)
        if (graph.is_open(n) && graph.old_id(n) == id) {
          ++walked;
          graph.expand(n);
        }
    }
  }

  // The components: those holding class nodes first (they keep one of those ids), then the others.
  struct Component {
    std::vector<std::uint32_t> class_ids;  // sorted
    std::uint32_t id = none;
    std::uint32_t key = none;
    std::uint32_t seed = none;
  };
  std::unordered_map<std::uint32_t, Component> components;  // by root
  for (std::uint32_t n = 0; n < graph.size(); ++n) {
    if (!graph.is_entity(n)) continue;
    Component& c = components[graph.find(n)];
    if (c.seed == none) c.seed = graph.entity(n);
  }
  std::vector<std::uint32_t> met = touched;
  for (const auto& [id, key] : graph.class_keys()) {
    met.push_back(id);
    if (const auto it = components.find(graph.find_class(id)); it != components.end()) it->second.class_ids.push_back(id);
  }
  sort_unique(met);
  std::vector<std::uint32_t> used;  // ids kept by a component
  for (auto& [root, c] : components) {
    if (c.class_ids.empty()) continue;
    std::sort(c.class_ids.begin(), c.class_ids.end());
    c.id = c.class_ids.front();
    c.key = graph.class_keys().at(c.id);
    for (std::size_t i = 1; i < c.class_ids.size(); ++i) labels.parent[graph.class_keys().at(c.class_ids[i])] = c.key;
    used.push_back(c.id);
  }
  // Components without class nodes: all their entities were explored; each takes the smallest unused id
  // it met, in the order of their seeds so that the result does not depend on hashing.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> explored;  // (seed, root)
  for (const auto& [root, c] : components)
    if (c.key == none) explored.emplace_back(c.seed, root);
  std::sort(explored.begin(), explored.end());
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> met_by;  // root -> ids its entities had
  if (!explored.empty())
    for (std::uint32_t n = 0; n < graph.size(); ++n)
      if (graph.is_entity(n) && graph.old_id(n) != none && components.at(graph.find(n)).key == none) met_by[graph.find(n)].push_back(graph.old_id(n));
  for (const auto& [seed, root] : explored) {
    std::vector<std::uint32_t>& ids = met_by[root];
    sort_unique(ids);
    for (std::uint32_t id : ids)
      if (std::find(used.begin(), used.end(), id) == used.end()) {
        components.at(root).id = id;
        used.push_back(id);
        break;
      }
  }
  // Every other class met vanished; its id is free (new classes take freed ids first).
  for (std::uint32_t id : met)
    if (std::find(used.begin(), used.end(), id) == used.end()) state.kill(id);
  for (const auto& [seed, root] : explored) {
    Component& c = components.at(root);
    if (c.id == none) c.id = state.new_slot();
    c.key = labels.new_key(c.id);
  }
  for (auto& [root, c] : components) state.mark_stale(c.id, c.seed);
  for (std::uint32_t n = 0; n < graph.size(); ++n)
    if (graph.is_entity(n)) labels.key_of[graph.entity(n)] = components.at(graph.find(n)).key;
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

/// Puts `value` into `slot`, lists and all. Assigning would copy the lists into the slot's allocator, which
/// for a built dual is its arena: an arena never frees, so every refresh would grow it.
template <class Class>
void replace_slot(Class& slot, Class&& value) {
  std::destroy_at(&slot);
  std::construct_at(&slot, std::move(value));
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
    replace_slot(sheets_[id], dual_detail::extract_sheet(topology, EdgeHandle(seed)));
    sheets_[id].id = SheetId(id);
  }
  chord_min_quad_.resize(chords_.size(), none);
  for (const auto& [id, seed] : take_stale(chords_, stale_chords_, stale_chord_seed_)) {
    replace_slot(chords_[id], dual_detail::extract_chord(topology, QuadHandle(seed)));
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
