// update_dual: relabel what an edit changed by a local connectivity check, and where that cannot rule out a
// split, a search outwards from the pieces that stops once at most one is still growing; refresh:
// recompute what is stale and renumber canonically.
#include "hexdual/dual/dual_update.h"

#include <algorithm>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include "../validate/union_find.h"
#include "hexdual/topology/make_room.h"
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

/// Every change an update makes to a HexDual, in order, with what it overwrote: an update that fails half-way
/// (it allocates as it explores, and can run out of memory anywhere) is undone, so update_dual is
/// all-or-nothing. Recording comes before each change, so a change is never made without its record; undo()
/// allocates nothing (a popped element goes back into the capacity it left). Label writes, two or three per
/// explored entity, are recorded in 12 bytes each; the rare rest (free ids, slot ids) through a function.
class UpdateUndo {
 public:
  UpdateUndo() {  // room for a local update (AP, FS: about a hundred writes) in one allocation each
    sizes_.reserve(12);  // six arrays each for sheets and chords
    arrays_.reserve(6);
    writes_.reserve(256);
    changes_.reserve(16);
  }
  /// Remembers the size of `v`, which the update only grows, to cut it back to.
  template <class T>
  void keep_size(std::vector<T>& v) {
    sizes_.push_back({&v, v.size(), [](void* p, std::size_t n) {
                        auto& w = *static_cast<std::vector<T>*>(p);
                        w.erase(w.begin() + static_cast<std::ptrdiff_t>(n), w.end());
                      }});
  }
  /// v[i] = value, recorded.
  void set(std::vector<std::uint32_t>& v, std::size_t i, std::uint32_t value) {
    writes_.push_back({array_index(v), static_cast<std::uint32_t>(i), v[i]});
    v[i] = value;
  }
  /// Appends to `v`, which is not one of the kept sizes (it also shrinks).
  void push(std::vector<std::uint32_t>& v, std::uint32_t value) {
    make_room(v, 1);
    record(&v, 0, 0, [](void* p, std::size_t, std::uint32_t) { static_cast<std::vector<std::uint32_t>*>(p)->pop_back(); });
    v.push_back(value);
  }
  std::uint32_t pop(std::vector<std::uint32_t>& v) {
    const std::uint32_t value = v.back();
    record(&v, 0, value, [](void* p, std::size_t, std::uint32_t old) { static_cast<std::vector<std::uint32_t>*>(p)->push_back(old); });
    v.pop_back();
    return value;
  }
  /// Sets the id of slot i of a list of sheets or chords.
  template <class Class>
  void set_slot_id(std::vector<Class>& slots, std::size_t i, decltype(Class::id) id) {
    record(&slots, i, slots[i].id.index(),
           [](void* p, std::size_t j, std::uint32_t old) { (*static_cast<std::vector<Class>*>(p))[j].id = decltype(Class::id)(old); });
    slots[i].id = id;
  }
  /// Puts everything back as it was when the sizes were kept. (Shortened key chains stay: they change no
  /// class, see old_class_id.)
  void undo() noexcept {
    for (auto it = writes_.rbegin(); it != writes_.rend(); ++it) (*arrays_[it->array])[it->index] = it->old;
    for (auto it = changes_.rbegin(); it != changes_.rend(); ++it) it->revert(it->target, it->index, it->old);
    for (const Size& size : sizes_) size.cut(size.target, size.size);
  }

 private:
  struct Write {
    std::uint32_t array;  // index into arrays_
    std::uint32_t index;
    std::uint32_t old;
  };
  using Revert = void (*)(void*, std::size_t, std::uint32_t);
  struct Change {
    void* target;
    std::size_t index;
    std::uint32_t old;
    Revert revert;
  };
  struct Size {
    void* target;
    std::size_t size;
    void (*cut)(void*, std::size_t);
  };
  std::uint32_t array_index(std::vector<std::uint32_t>& v) {
    for (std::uint32_t a = 0; a < arrays_.size(); ++a)
      if (arrays_[a] == &v) return a;
    arrays_.push_back(&v);
    return static_cast<std::uint32_t>(arrays_.size() - 1);
  }
  void record(void* target, std::size_t index, std::uint32_t old, Revert revert) {
    changes_.push_back({target, index, old, revert});
  }
  std::vector<std::vector<std::uint32_t>*> arrays_;  // the label arrays written (a handful)
  std::vector<Write> writes_;
  std::vector<Change> changes_;
  std::vector<Size> sizes_;
};

/// One kind of class (sheets or chords) of a HexDual, and what an edit did to its entities.
template <class Class>
struct ClassState {
  UpdateUndo& undo;
  ClassLabels& labels;
  std::vector<Class>& slots;
  std::size_t& live;
  std::vector<std::uint32_t>& stale;
  std::vector<std::uint32_t>& seed_of;  // by id
  std::vector<std::uint32_t>& free_ids;

  /// Remembers the sizes of what the update grows (before it changes anything).
  void keep_sizes() {
    undo.keep_size(labels.key_of);
    undo.keep_size(labels.parent);
    undo.keep_size(labels.id_of);
    undo.keep_size(slots);
    undo.keep_size(stale);
    undo.keep_size(seed_of);
  }
  void mark_stale(std::uint32_t id, std::uint32_t seed) {
    if (seed_of.size() <= id) seed_of.resize(id + 1, none);
    if (seed_of[id] == none) stale.push_back(id);
    undo.set(seed_of, id, seed);
  }
  std::uint32_t new_key(std::uint32_t id) {
    make_room(labels.parent, 1);  // both allocations before the first change
    make_room(labels.id_of, 1);
    return labels.new_key(id);
  }
  std::uint32_t new_slot() {
    std::uint32_t id = 0;
    if (!free_ids.empty()) {
      id = undo.pop(free_ids);
    } else {
      id = static_cast<std::uint32_t>(slots.size());
      slots.emplace_back();
    }
    undo.set_slot_id(slots, id, decltype(Class::id)(id));
    ++live;
    return id;
  }
  /// The slot's lists stay until refresh drops them (clearing them could not be undone without allocating).
  void kill(std::uint32_t id) {
    if (!slots[id].id.is_valid()) return;
    undo.push(free_ids, id);
    undo.set_slot_id(slots, id, decltype(Class::id)());
    --live;
    if (id < seed_of.size() && seed_of[id] != none) undo.set(seed_of, id, listed_without_seed);  // stays listed once
  }
};

struct ClassEdit {
  std::vector<std::uint32_t> region;   // live entities whose links may have changed (old or created)
  std::vector<std::uint32_t> created;  // entities that did not exist before (no old label)
  std::vector<std::uint32_t> deleted;  // entities that existed before and are gone
};

/// The class id of entity x before the update (none if unlabelled), shortening the key chain it walks
/// (merges point keys at keys, so chains grow over many updates; a root keeps its id).
/// The chains are shortened before this update merges anything (merges come at the end of relabel), so
/// they point at roots of the keys before the update, ancestors of the keys they leave: the same classes
/// whether or not the update is later undone, so the shortening is not recorded.
std::uint32_t old_class_id(ClassLabels& labels, std::uint32_t x) {
  if (x >= labels.key_of.size() || labels.key_of[x] == none) return none;
  std::uint32_t key = labels.key_of[x];
  std::uint32_t root = key;
  while (labels.parent[root] != root) root = labels.parent[root];
  while (labels.parent[key] != root && key != root) key = std::exchange(labels.parent[key], root);
  return labels.id_of[root];
}

/// A map from 32-bit keys to 32-bit values (keys below `none`), open addressing with linear probing,
/// doubling when half full: a lookup is a multiply and a probe or two, and the memory is proportional to
/// the number of keys (what the update explored), never to the mesh.
class FlatIndex {
 public:
  FlatIndex() { rehash(64); }
  [[nodiscard]] std::uint32_t find(std::uint32_t key) const {
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      if (keys_[i] == key) return values_[i];
      if (keys_[i] == none) return none;
    }
  }
  /// Sets the value of a key that is present.
  void assign(std::uint32_t key, std::uint32_t value) {
    for (std::size_t i = slot(key);; i = (i + 1) & mask_)
      if (keys_[i] == key) {
        values_[i] = value;
        return;
      }
  }
  /// Inserts (key, value) unless key is present; returns the value held and whether it was inserted.
  std::pair<std::uint32_t, bool> insert(std::uint32_t key, std::uint32_t value) {
    if (2 * (size_ + 1) > keys_.size()) rehash(2 * keys_.size());
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      if (keys_[i] == key) return {values_[i], false};
      if (keys_[i] == none) {
        keys_[i] = key;
        values_[i] = value;
        ++size_;
        return {value, true};
      }
    }
  }

 private:
  [[nodiscard]] std::size_t slot(std::uint32_t key) const {
    return static_cast<std::size_t>((std::uint64_t{key} * 0x9E3779B97F4A7C15ULL) >> shift_);
  }
  void rehash(std::size_t capacity) {  // capacity: a power of two
    std::vector<std::uint32_t> keys(capacity, none), values(capacity, none);
    keys.swap(keys_);
    values.swap(values_);
    mask_ = capacity - 1;
    shift_ = 64;
    for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
    size_ = 0;
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i] != none) insert(keys[i], values[i]);
  }
  std::vector<std::uint32_t> keys_, values_;
  std::size_t size_ = 0;
  std::size_t mask_ = 0;
  int shift_ = 64;
};

/// Marks a label that holds a node of the update instead of a key (keys and nodes stay below it).
constexpr std::uint32_t node_tag = 0x80000000U;

/// The graph of one update: the entities explored so far (the region, the entities one link away, and what
/// the search for connections walked), a node per class met, and a union-find over both. An explored entity
/// is expanded once all its links are in the union-find; the region is expanded from the start. Every array
/// is by node (or by class met), so the update's memory and time follow what it explores. An entity's node
/// is found through its label: once explored, its old class is kept with its node and its label holds the
/// node (tagged) until relabel() gives it its new key, so a lookup is one read of the labels.
template <class Links>
class UpdateGraph {
 public:
  struct ClassMet {
    std::uint32_t id = none;    // its id before the update
    std::uint32_t node = none;  // its element in the union-find
    std::uint32_t key = none;   // the root of a key that labelled it before the update (none: none met)
    bool touched = false;       // held a deleted or region entity
    bool resolved = false;      // it is known which component its unexplored entities join
    std::vector<std::uint32_t> open;  // its nodes that were open when added (some expanded since)
  };

  UpdateGraph(ClassLabels& labels, UpdateUndo& undo, const Links& links, const std::vector<std::uint32_t>& touched)
      : labels_(labels), undo_(undo), links_(links) {
    for (std::uint32_t id : touched) classes_[class_index(id)].touched = true;
  }

  /// Elements of the union-find: the entities' nodes and the classes' nodes, by index.
  [[nodiscard]] std::uint32_t size() const { return static_cast<std::uint32_t>(entity_.size()); }
  [[nodiscard]] bool is_entity(std::uint32_t n) const { return entity_[n] != none; }
  [[nodiscard]] std::uint32_t entity(std::uint32_t n) const { return entity_[n]; }
  /// The class (index into classes()) that labelled entity node n before the update, or none.
  [[nodiscard]] std::uint32_t class_of(std::uint32_t n) const { return class_of_[n]; }
  [[nodiscard]] bool expanded(std::uint32_t n) const { return expanded_[n] != 0; }
  /// Open: explored, not expanded, of a touched class: the unexplored rest of its class may hang on it.
  [[nodiscard]] bool is_open(std::uint32_t n) const {
    return !expanded(n) && class_of_[n] != none && classes_[class_of_[n]].touched;
  }
  std::uint32_t find(std::uint32_t n) { return sets_.find(n); }
  void unite(std::uint32_t a, std::uint32_t b) { sets_.unite(a, b); }
  [[nodiscard]] std::vector<ClassMet>& classes() { return classes_; }
  /// Scratch by node, for race(): the front whose search grows the component rooted there.
  [[nodiscard]] std::uint32_t& front_at(std::uint32_t root) { return front_[root]; }

  /// The node of entity x, added if new. An untouched class lost nothing, so its node joins its class's.
  std::uint32_t add(std::uint32_t x) { return add_fresh(x).first; }
  /// The same, and whether x was new.
  std::pair<std::uint32_t, bool> add_fresh(std::uint32_t x) {
    const std::uint32_t label = labels_.key_of[x];
    if (label != none && (label & node_tag) != 0) return {label & ~node_tag, false};
    const std::uint32_t id = old_class_id(labels_, x);
    const std::uint32_t c = id == none ? none : class_index(id);
    const std::uint32_t n = push_node(x, c);
    if (c != none) {
      ClassMet& k = classes_[c];
      if (k.key == none) {
        k.key = label;
        while (labels_.parent[k.key] != k.key) k.key = labels_.parent[k.key];
      }
      if (k.touched) k.open.push_back(n);
      else sets_.unite(n, k.node);
    }
    undo_.set(labels_.key_of, x, n | node_tag);
    return {n, true};
  }
  /// Calls f(y) for every entity y linked to node n, and marks n expanded (the caller unites them).
  template <class F>
  void expand(std::uint32_t n, F f) {
    expanded_[n] = 1;
    links_.for_each_neighbour(entity_[n], f);
  }
  void expand(std::uint32_t n) {
    expand(n, [&](std::uint32_t y) { sets_.unite(n, add(y)); });
  }
  /// True when every open node of class c lies in one component (or there is none); drops from its list
  /// the nodes expanded since. `root` gets that component's root (none when there is no open node).
  bool open_in_one_component(std::uint32_t c, std::uint32_t& root) {
    std::vector<std::uint32_t>& open = classes_[c].open;
    std::erase_if(open, [&](std::uint32_t n) { return expanded(n); });
    root = none;
    for (std::uint32_t n : open) {
      const std::uint32_t r = find(n);
      if (root != none && r != root) return false;
      root = r;
    }
    return true;
  }

 private:
  std::uint32_t push_node(std::uint32_t entity, std::uint32_t c) {
    const std::uint32_t n = sets_.add();
    entity_.push_back(entity);
    class_of_.push_back(c);
    expanded_.push_back(entity == none ? 1 : 0);  // a class's node is never open
    front_.push_back(none);
    return n;
  }
  std::uint32_t class_index(std::uint32_t id) {
    const auto [c, inserted] = class_index_.insert(id, static_cast<std::uint32_t>(classes_.size()));
    if (inserted) {
      ClassMet& k = classes_.emplace_back();
      k.id = id;
      k.node = push_node(none, none);
    }
    return c;
  }

  ClassLabels& labels_;
  UpdateUndo& undo_;
  const Links& links_;
  validation::UnionFind sets_;
  FlatIndex class_index_;  // class id -> index in classes_
  std::vector<ClassMet> classes_;
  std::vector<std::uint32_t> entity_;    // by node (none for a class's node)
  std::vector<std::uint32_t> class_of_;  // by node
  std::vector<char> expanded_;
  std::vector<std::uint32_t> front_;
};

/// Resolves the touched class c whose open nodes lie in more than one component by searching outwards
/// from all of those components in turn, one node each, until at most one of them has open nodes left:
/// components whose searches meet join, and a component whose search runs dry is complete. Each round
/// reads one node per growing search, so the cost is about (number of components) x (all but the largest),
/// never the whole class unless it really split into pieces of comparable size. Returns the number of
/// nodes expanded.
template <class Links>
std::size_t race(UpdateGraph<Links>& graph, std::uint32_t c) {
  struct Front {
    std::vector<std::uint32_t> queue;
    std::size_t head = 0;
    std::uint32_t root = none;  // the component it grows
    bool alive = true;
    bool scheduled = false;  // in the next round's list
    [[nodiscard]] bool pending() const { return alive && head < queue.size(); }
  };
  std::vector<Front> fronts;
  for (std::uint32_t n : graph.classes()[c].open) {
    if (graph.expanded(n)) continue;
    const std::uint32_t r = graph.find(n);
    std::uint32_t& f = graph.front_at(r);
    if (f == none) {
      f = static_cast<std::uint32_t>(fronts.size());
      fronts.emplace_back().root = r;
    }
    fronts[f].queue.push_back(n);
  }
  std::vector<std::uint32_t> round, next;
  const auto schedule = [&](std::uint32_t f) {
    if (fronts[f].scheduled || !fronts[f].pending()) return;
    fronts[f].scheduled = true;
    next.push_back(f);
  };
  // Joins the components of a and b, and their fronts (the smaller queue into the larger).
  const auto join = [&](std::uint32_t a, std::uint32_t b) {
    const std::uint32_t ra = graph.find(a), rb = graph.find(b);
    if (ra == rb) return;
    std::uint32_t fa = std::exchange(graph.front_at(ra), none);
    std::uint32_t fb = std::exchange(graph.front_at(rb), none);
    graph.unite(ra, rb);
    if (fa == none) std::swap(fa, fb);
    if (fa == none) return;
    if (fb != none) {
      if (fronts[fa].queue.size() - fronts[fa].head < fronts[fb].queue.size() - fronts[fb].head) std::swap(fa, fb);
      Front& big = fronts[fa];
      Front& small = fronts[fb];
      big.queue.insert(big.queue.end(), small.queue.begin() + static_cast<std::ptrdiff_t>(small.head), small.queue.end());
      small.alive = false;
      small.queue = {};
    }
    fronts[fa].root = graph.find(ra);
    graph.front_at(fronts[fa].root) = fa;
    schedule(fa);
  };
  std::size_t expanded = 0;
  for (std::uint32_t f = 0; f < fronts.size(); ++f) schedule(f);
  while (next.size() > 1) {
    round.swap(next);
    next.clear();
    for (std::uint32_t f : round) fronts[f].scheduled = false;
    for (std::uint32_t f : round) {
      if (!fronts[f].pending()) continue;
      const std::uint32_t n = fronts[f].queue[fronts[f].head++];
      if (!graph.expanded(n)) {
        ++expanded;
        // The links one by one, so that fronts meeting through n join before n's new neighbours are queued.
        graph.expand(n, [&](std::uint32_t y) {
          const auto [m, fresh] = graph.add_fresh(y);
          join(n, m);
          if (fresh && graph.is_open(m) && graph.class_of(m) == c) {
            const std::uint32_t g = graph.front_at(graph.find(n));
            fronts[g].queue.push_back(m);
            schedule(g);
          }
        });
      }
      if (fronts[f].alive) schedule(f);
    }
    std::erase_if(next, [&](std::uint32_t f) {
      if (fronts[f].pending()) return false;
      fronts[f].scheduled = false;
      return true;
    });
  }
  for (const Front& f : fronts)
    if (f.alive) graph.front_at(f.root) = none;
  return expanded;
}

/// Relabels after an edit (see dual_update.h for the argument). The graph starts as the region, expanded,
/// and the entities one link away. A touched class is resolved when its open nodes lie in one component
/// (its unexplored rest hangs on them, along links the edit did not change, so it joins that component) or
/// when it has none; a resolved class's node joins that component, which can resolve others. A class left
/// unresolved may have split: race() searches outwards until it is resolved. Then each component is one
/// class after the edit. A component that holds class nodes keeps the smallest of their ids and the key of
/// that class (the others are merged into it, O(1) through their keys: their unexplored entities follow);
/// a component without any (all its entities were explored) gets a fresh key and an unused id it met, or a
/// new one. Explored entities take their component's key. Returns the number of nodes the races expanded.
template <class Class, class Links>
std::size_t relabel(ClassState<Class>& state, const Links& links, ClassEdit edit) {
  ClassLabels& labels = state.labels;
  UpdateUndo& undo = state.undo;
  state.keep_sizes();
  if (labels.key_of.size() < links.capacity()) labels.key_of.resize(links.capacity(), none);
  if (labels.parent.size() >= node_tag || labels.key_of.size() >= node_tag)
    throw std::length_error("update_dual: more than 2^31 keys or entities");
  std::vector<std::uint32_t> touched;
  for (std::uint32_t x : edit.deleted) {
    if (const std::uint32_t id = old_class_id(labels, x); id != none) touched.push_back(id);
    undo.set(labels.key_of, x, none);
  }
  for (std::uint32_t x : edit.created) undo.set(labels.key_of, x, none);
  sort_unique(edit.region);
  std::vector<std::uint32_t> region;
  for (std::uint32_t x : edit.region) {
    if (const std::uint32_t id = old_class_id(labels, x); id != none) touched.push_back(id);
    if (links.in_class(x)) region.push_back(x);
    else undo.set(labels.key_of, x, none);
  }
  sort_unique(touched);
  if (region.empty() && touched.empty()) return 0;

  UpdateGraph<Links> graph(labels, undo, links, touched);
  std::vector<std::uint32_t> region_nodes;
  region_nodes.reserve(region.size());
  for (std::uint32_t x : region) region_nodes.push_back(graph.add(x));
  for (std::uint32_t n : region_nodes) graph.expand(n);
  // An unlabelled entity that is not in the region should not occur (it would be created, or have changed
  // links); if one does, its links are read too, so that nothing rests on its missing label.
  for (std::uint32_t n = 0; n < graph.size(); ++n)
    if (graph.is_entity(n) && !graph.expanded(n) && graph.class_of(n) == none) graph.expand(n);

  std::size_t walked = 0;
  auto& classes = graph.classes();
  std::vector<std::uint32_t> unresolved;  // indices into classes
  for (std::uint32_t c = 0; c < classes.size(); ++c)
    if (classes[c].touched) unresolved.push_back(c);
  // Resolves what the components show; true when every touched class is resolved.
  const auto settle = [&] {
    for (bool progress = true; progress;) {
      progress = false;
      std::erase_if(unresolved, [&](std::uint32_t c) {
        std::uint32_t root = none;
        if (!graph.open_in_one_component(c, root)) return false;
        if (root != none) graph.unite(root, classes[c].node);
        classes[c].resolved = true;
        progress = true;
        return true;
      });
    }
    return unresolved.empty();
  };
  while (!settle()) {
    const std::uint32_t c = unresolved.front();
    walked += race(graph, c);
    // race() leaves at most one component with open nodes of c; were it otherwise, walk them all.
    for (std::uint32_t root = none; !graph.open_in_one_component(c, root);) {
      const std::vector<std::uint32_t> open = classes[c].open;
      for (std::uint32_t n : open)
        if (!graph.expanded(n)) {
          ++walked;
          graph.expand(n);
        }
    }
  }

  // The components, by root node: each entity's component, and the first entity met in it (its seed).
  const std::uint32_t nodes = graph.size();
  std::vector<std::uint32_t> seed(nodes, none), id(nodes, none), key(nodes, none);
  for (std::uint32_t n = 0; n < nodes; ++n)
    if (graph.is_entity(n))
      if (std::uint32_t& s = seed[graph.find(n)]; s == none) s = graph.entity(n);
  // Components holding class nodes keep the smallest of their ids and its key; the others' keys point there.
  std::vector<char> used(classes.size(), 0);  // by class met: its id is kept by a component
  std::vector<std::pair<std::uint32_t, std::uint32_t>> by_root;  // (root, class id)
  FlatIndex class_by_id;
  for (std::uint32_t c = 0; c < classes.size(); ++c) {
    class_by_id.insert(classes[c].id, c);
    if (classes[c].key == none) continue;  // no entity of it was met: it only lost entities
    const std::uint32_t r = graph.find(classes[c].node);
    if (seed[r] != none) by_root.emplace_back(r, classes[c].id);
  }
  std::sort(by_root.begin(), by_root.end());
  for (std::size_t i = 0; i < by_root.size(); ++i) {
    const auto [r, class_id] = by_root[i];
    const auto& k = classes[class_by_id.find(class_id)];
    if (i == 0 || by_root[i - 1].first != r) {
      id[r] = class_id;
      key[r] = k.key;
      used[class_by_id.find(class_id)] = 1;
    } else {
      undo.set(labels.parent, k.key, key[r]);
    }
  }
  // Components without class nodes: all their entities were explored; each takes the smallest unused id
  // it met, in the order of their seeds so that the result does not depend on the order of exploring.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> explored;  // (seed, root)
  std::vector<std::pair<std::uint32_t, std::uint32_t>> met_by;   // (root, id its entities had)
  for (std::uint32_t n = 0; n < nodes; ++n) {
    if (!graph.is_entity(n)) continue;
    const std::uint32_t r = graph.find(n);
    if (key[r] != none) continue;
    if (seed[r] == graph.entity(n)) explored.emplace_back(seed[r], r);
    if (graph.class_of(n) != none && (met_by.empty() || met_by.back() != std::pair{r, classes[graph.class_of(n)].id}))
      met_by.emplace_back(r, classes[graph.class_of(n)].id);
  }
  std::sort(explored.begin(), explored.end());
  sort_unique(met_by);
  for (const auto& [s, r] : explored) {
    for (auto it = std::lower_bound(met_by.begin(), met_by.end(), std::pair{r, std::uint32_t{0}});
         it != met_by.end() && it->first == r; ++it)
      if (char& u = used[class_by_id.find(it->second)]; !u) {
        u = 1;
        id[r] = it->second;
        break;
      }
  }
  // Every other class met vanished; its id is free (new classes take freed ids first).
  std::vector<std::uint32_t> vanished;
  for (std::uint32_t c = 0; c < classes.size(); ++c)
    if (!used[c]) vanished.push_back(classes[c].id);
  std::sort(vanished.begin(), vanished.end());
  for (std::uint32_t v : vanished) state.kill(v);
  for (const auto& [s, r] : explored) {
    if (id[r] == none) id[r] = state.new_slot();
    key[r] = state.new_key(id[r]);
  }
  for (std::uint32_t r = 0; r < nodes; ++r)
    if (seed[r] != none) state.mark_stale(id[r], seed[r]);
  for (std::uint32_t n = 0; n < nodes; ++n)
    if (graph.is_entity(n)) undo.set(labels.key_of, graph.entity(n), key[graph.find(n)]);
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
    // All-or-nothing: what the update changes is undone if anything throws (it can run out of memory).
    UpdateUndo undo;
    const std::size_t live_sheets = dual.live_sheets_;
    const std::size_t live_chords = dual.live_chords_;
    try {
      report = relabel_both(dual, after, std::move(sheets), std::move(chords), hex_changed, undo);
    } catch (...) {
      undo.undo();
      dual.live_sheets_ = live_sheets;
      dual.live_chords_ = live_chords;
      throw;
    }
    if (changed) dual.canonical_ = false;
    return report;
  }

 private:
  static DualUpdateReport relabel_both(HexDual& dual, const HexTopology& after, ClassEdit sheets, ClassEdit chords,
                                       const std::vector<QuadHandle>& hex_changed, UpdateUndo& undo) {
    DualUpdateReport report;
    ClassState<Sheet> sheet_state{undo, dual.sheet_labels_, dual.sheets_, dual.live_sheets_, dual.stale_sheets_,
                                  dual.stale_sheet_seed_, dual.free_sheet_ids_};
    report.edges_walked = relabel(sheet_state, SheetLinks{after}, std::move(sheets));
    ClassState<Chord> chord_state{undo, dual.chord_labels_, dual.chords_, dual.live_chords_, dual.stale_chords_,
                                  dual.stale_chord_seed_, dual.free_chord_ids_};
    report.quads_walked = relabel(chord_state, ChordLinks{after}, std::move(chords));
    // Sheets whose partition did not change can still cross quads that changed hexes (boundary, hexes).
    for (QuadHandle q : hex_changed)
      if (after.is_alive(q))
        for (EdgeHandle e : after.quad_edges(q))
          if (const SheetId s = dual.sheet_of(e); s.is_valid()) sheet_state.mark_stale(s.index(), e.index());
    return report;
  }
};

DualUpdateReport update_dual(HexDual& dual, const HexTopology& after, const TopologyChange& change,
                             const DualUpdateHints& hints) {
  return DualUpdater::update(dual, after, change, hints);
}

namespace {

/// The stale ids still in use, with their seeds (changes nothing).
template <class Class>
std::vector<std::pair<std::uint32_t, std::uint32_t>> stale_in_use(const std::vector<Class>& slots,
                                                                   const std::vector<std::uint32_t>& stale,
                                                                   const std::vector<std::uint32_t>& seed_of) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> result;
  for (std::uint32_t id : stale)
    if (seed_of[id] != none && seed_of[id] != listed_without_seed && slots[id].id.is_valid())
      result.emplace_back(id, seed_of[id]);
  sort_unique(result);  // in case an id was listed twice
  return result;
}

/// Clears the stale marks (allocates nothing).
void clear_stale(std::vector<std::uint32_t>& stale, std::vector<std::uint32_t>& seed_of) {
  for (std::uint32_t id : stale) seed_of[id] = none;
  stale.clear();
}

/// Puts `value` into `slot`, lists and all. Assigning would copy the lists into the slot's allocator, which
/// for a built dual is its arena: an arena never frees, so every refresh would grow it.
template <class Class>
void replace_slot(Class& slot, Class&& value) {
  std::destroy_at(&slot);
  std::construct_at(&slot, std::move(value));
}

/// The canonical renumbering of the used slots (by `key`), prepared so that carrying it out allocates nothing.
template <class Class>
struct Renumbering {
  std::vector<std::uint32_t> order;   // the used ids, by key: new id i is order[i]
  std::vector<std::uint32_t> new_id;  // by old id (none for an unused one)
  std::vector<Class> renumbered;      // empty, with room for all

  template <class Key>
  Renumbering(const std::vector<Class>& slots, Key key) : new_id(slots.size(), none) {
    for (std::uint32_t id = 0; id < slots.size(); ++id)
      if (slots[id].id.is_valid()) order.push_back(id);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
    for (std::uint32_t i = 0; i < order.size(); ++i) new_id[order[i]] = i;
    renumbered.reserve(order.size());
  }
  /// Compacts `slots` into the new order, and rewrites the labels' ids to match.
  void apply(std::vector<Class>& slots, ClassLabels& labels) {
    for (std::uint32_t old : order) {
      Class& c = renumbered.emplace_back(std::move(slots[old]));
      c.id = decltype(c.id)(new_id[old]);
    }
    slots = std::move(renumbered);
    for (std::uint32_t k = 0; k < labels.parent.size(); ++k)
      if (labels.parent[k] == k) labels.id_of[k] = labels.id_of[k] < new_id.size() ? new_id[labels.id_of[k]] : none;
  }
};

/// Where each stale id's recomputed class is in `fresh` (none for the others).
std::vector<std::uint32_t> position_of(std::size_t slots, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& stale) {
  std::vector<std::uint32_t> position(slots, none);
  for (std::uint32_t i = 0; i < stale.size(); ++i) position[stale[i].first] = i;
  return position;
}

}  // namespace

// All-or-nothing: everything that allocates (the recomputed sheets and chords, the renumbering) is made
// first; the dual then changes without allocating, so a refresh that runs out of memory changes nothing.
void HexDual::refresh(const HexTopology& topology) {
  const auto stale_sheets = stale_in_use(sheets_, stale_sheets_, stale_sheet_seed_);
  const auto stale_chords = stale_in_use(chords_, stale_chords_, stale_chord_seed_);
  std::vector<Sheet> fresh_sheets;
  fresh_sheets.reserve(stale_sheets.size());
  for (const auto& [id, seed] : stale_sheets) fresh_sheets.push_back(dual_detail::extract_sheet(topology, EdgeHandle(seed)));
  std::vector<Chord> fresh_chords;
  fresh_chords.reserve(stale_chords.size());
  for (const auto& [id, seed] : stale_chords) fresh_chords.push_back(dual_detail::extract_chord(topology, QuadHandle(seed)));
  std::vector<std::uint32_t> min_quad = chord_min_quad_;
  min_quad.resize(chords_.size(), none);
  for (std::size_t i = 0; i < stale_chords.size(); ++i)
    min_quad[stale_chords[i].first] = std::min_element(fresh_chords[i].quads.begin(), fresh_chords[i].quads.end())->index();
  std::optional<Renumbering<Sheet>> sheet_order;
  std::optional<Renumbering<Chord>> chord_order;
  std::vector<std::uint32_t> renumbered_min_quad;
  if (!canonical_) {
    const std::vector<std::uint32_t> sheet_position = position_of(sheets_.size(), stale_sheets);
    sheet_order.emplace(sheets_, [&](std::uint32_t id) {
      return (sheet_position[id] != none ? fresh_sheets[sheet_position[id]] : sheets_[id]).edges.front();
    });
    chord_order.emplace(chords_, [&](std::uint32_t id) { return min_quad[id]; });
    for (std::uint32_t old : chord_order->order) renumbered_min_quad.push_back(min_quad[old]);
  }

  // From here on nothing allocates.
  for (std::size_t i = 0; i < stale_sheets.size(); ++i) {
    const std::uint32_t id = stale_sheets[i].first;
    replace_slot(sheets_[id], std::move(fresh_sheets[i]));
    sheets_[id].id = SheetId(id);
  }
  for (std::size_t i = 0; i < stale_chords.size(); ++i) {
    const std::uint32_t id = stale_chords[i].first;
    replace_slot(chords_[id], std::move(fresh_chords[i]));
    chords_[id].id = ChordId(id);
  }
  clear_stale(stale_sheets_, stale_sheet_seed_);
  clear_stale(stale_chords_, stale_chord_seed_);
  chord_min_quad_ = std::move(min_quad);
  if (canonical_) return;
  free_sheet_ids_.clear();  // renumbering leaves no unused id
  free_chord_ids_.clear();
  stale_sheet_seed_.clear();
  stale_chord_seed_.clear();
  sheet_order->apply(sheets_, sheet_labels_);
  chord_order->apply(chords_, chord_labels_);
  chord_min_quad_ = std::move(renumbered_min_quad);
  for (Chord& chord : chords_) {
    const auto sides = topology.quad_edges(chord.quads.front());
    chord.sheets = {sheet_of(sides[0]), sheet_of(sides[1])};
    if (chord.sheets[1] < chord.sheets[0]) std::swap(chord.sheets[0], chord.sheets[1]);
  }
  canonical_ = true;
}

}  // namespace hexdual
