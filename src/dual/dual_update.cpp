// update_dual: drop the touched sheets and chords, re-extract them locally, renumber as a rebuild would.
#include "hexdual/dual/dual_update.h"

#include <algorithm>

#include "dual_extract.h"

namespace hexdual {

using dual_detail::invalid_index;

namespace {

template <class T>
void sort_unique(std::vector<T>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

/// The old sheets and chords an edit touched, and where to look for the new ones.
struct Touched {
  std::vector<std::uint32_t> sheets;
  std::vector<std::uint32_t> chords;
  std::vector<EdgeHandle> seed_edges;
  std::vector<QuadHandle> seed_quads;
};

Touched find_touched(const HexDual& dual, const HexTopology& after, const TopologyChange& change,
                     const DualUpdateHints& hints) {
  Touched touched;
  const auto touch_edge = [&](EdgeHandle e) {
    if (const SheetId s = dual.sheet_of(e); s.is_valid()) touched.sheets.push_back(s.index());
  };
  const auto touch_quad = [&](QuadHandle q) {
    const ChordId c = dual.chord_of(q);
    if (!c.is_valid()) return;
    touched.chords.push_back(c.index());
    for (SheetId s : dual.chord(c).sheets) touched.sheets.push_back(s.index());
  };
  const auto touch_live_quad = [&](QuadHandle q) {
    if (!after.is_alive(q)) return;
    touch_quad(q);
    touched.seed_quads.push_back(q);
    for (EdgeHandle e : after.quad_edges(q)) {
      touch_edge(e);
      touched.seed_edges.push_back(e);
    }
  };
  for (EdgeHandle e : change.deleted_edges) touch_edge(e);
  for (EdgeHandle e : hints.modified_edges) touch_edge(e);
  for (QuadHandle q : change.deleted_quads) touch_quad(q);
  for (QuadHandle q : hints.modified_quads) touch_live_quad(q);
  for (QuadHandle q : change.created_quads) touch_live_quad(q);
  for (const auto* hexes : {&change.created_hexes, &change.modified_hexes})
    for (HexHandle h : *hexes)
      if (after.is_alive(h))
        for (QuadHandle q : after.hex_quads(h)) touch_live_quad(q);
  touched.seed_edges.insert(touched.seed_edges.end(), change.created_edges.begin(), change.created_edges.end());
  touched.seed_edges.insert(touched.seed_edges.end(), hints.modified_edges.begin(), hints.modified_edges.end());
  sort_unique(touched.sheets);
  sort_unique(touched.chords);
  return touched;
}

template <class T>
void grow(std::vector<T>& v, std::size_t size) {
  if (v.size() < size) v.resize(size, invalid_index);
}

/// Merges `kept` (in order) and `fresh` (any order) by `key`, into `out`.
template <class T, class Key>
void merge_by(std::vector<T>& kept, std::vector<T>& fresh, std::vector<T>& out, Key key) {
  std::sort(fresh.begin(), fresh.end(), [&](const T& a, const T& b) { return key(a) < key(b); });
  out.clear();
  out.reserve(kept.size() + fresh.size());
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < kept.size() || j < fresh.size()) {
    const bool take_kept = j == fresh.size() || (i < kept.size() && key(kept[i]) < key(fresh[j]));
    out.push_back(std::move(take_kept ? kept[i++] : fresh[j++]));
  }
}

}  // namespace

void update_dual(HexDual& dual, const HexTopology& after, const TopologyChange& change, const DualUpdateHints& hints) {
  Touched touched = find_touched(dual, after, change, hints);
  grow(dual.edge_min_edge_, after.edge_capacity());
  grow(dual.sheet_by_min_edge_, after.edge_capacity());
  grow(dual.quad_min_quad_, after.quad_capacity());
  grow(dual.chord_by_min_quad_, after.quad_capacity());

  // Drop the touched sheets and chords, keeping their surviving edges and quads as seeds.
  std::vector<Sheet> kept_sheets;
  std::vector<Chord> kept_chords;
  std::size_t next = 0;
  for (Sheet& sheet : dual.sheets_) {
    if (next < touched.sheets.size() && touched.sheets[next] == sheet.id.index()) {
      ++next;
      for (EdgeHandle e : sheet.edges) {
        dual.edge_min_edge_[e.index()] = invalid_index;
        touched.seed_edges.push_back(e);
      }
    } else {
      kept_sheets.push_back(std::move(sheet));
    }
  }
  next = 0;
  for (Chord& chord : dual.chords_) {
    if (next < touched.chords.size() && touched.chords[next] == chord.id.index()) {
      ++next;
      for (QuadHandle q : chord.quads) {
        dual.quad_min_quad_[q.index()] = invalid_index;
        touched.seed_quads.push_back(q);
      }
    } else {
      kept_chords.push_back(std::move(chord));
    }
  }

  // Re-extract from the seeds.
  std::vector<Sheet> fresh_sheets;
  for (EdgeHandle e : touched.seed_edges) {
    if (!after.is_alive(e) || dual.edge_min_edge_[e.index()] != invalid_index || after.edge_valence(e) == 0) continue;
    Sheet& sheet = fresh_sheets.emplace_back(dual_detail::extract_sheet(after, e));
    for (EdgeHandle x : sheet.edges) dual.edge_min_edge_[x.index()] = sheet.edges.front().index();
  }
  std::vector<Chord> fresh_chords;
  for (QuadHandle q : touched.seed_quads) {
    if (!after.is_alive(q) || dual.quad_min_quad_[q.index()] != invalid_index || after.num_quad_hexes(q) == 0) continue;
    Chord& chord = fresh_chords.emplace_back(dual_detail::extract_chord(after, q));
    const QuadHandle smallest = *std::min_element(chord.quads.begin(), chord.quads.end());
    for (QuadHandle x : chord.quads) dual.quad_min_quad_[x.index()] = smallest.index();
  }

  // Renumber as a rebuild would: sheets by smallest edge, chords by smallest quad.
  merge_by(kept_sheets, fresh_sheets, dual.sheets_, [](const Sheet& s) { return s.edges.front(); });
  for (std::size_t i = 0; i < dual.sheets_.size(); ++i) {
    Sheet& sheet = dual.sheets_[i];
    sheet.id = SheetId(static_cast<std::uint32_t>(i));
    dual.sheet_by_min_edge_[sheet.edges.front().index()] = sheet.id.index();
  }
  const auto smallest_quad = [&](const Chord& c) { return dual.quad_min_quad_[c.quads.front().index()]; };
  merge_by(kept_chords, fresh_chords, dual.chords_, smallest_quad);
  for (std::size_t i = 0; i < dual.chords_.size(); ++i) {
    Chord& chord = dual.chords_[i];
    chord.id = ChordId(static_cast<std::uint32_t>(i));
    dual.chord_by_min_quad_[smallest_quad(chord)] = chord.id.index();
    const auto sides = after.quad_edges(chord.quads.front());
    chord.sheets = {dual.sheet_of(sides[0]), dual.sheet_of(sides[1])};
    if (chord.sheets[1] < chord.sheets[0]) std::swap(chord.sheets[0], chord.sheets[1]);
  }
}

}  // namespace hexdual
