#include "hexdual/search/moves.h"

#include <algorithm>
#include <optional>
#include <array>
#include <set>
#include <sstream>
#include <stdexcept>

#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/face_shrink.h"
#include "hexdual/ops/open_collapse.h"
#include "hexdual/ops/open_collapse_candidates.h"
#include "hexdual/ops/operation_error.h"

namespace hexdual {
namespace {

template <class Check>
bool passes(Check&& check) {
  try {
    check();
    return true;
  } catch (const OperationError&) {
    return false;
  }
}

int shared_edge_count(const HexTopology& t, QuadHandle a, QuadHandle b) {
  int k = 0;
  for (EdgeHandle e : t.quad_edges(a))
    if (t.local_edge(b, e) >= 0) ++k;
  return k;
}

// The other pillow hex of h (the hex across 5 or more of h's quads), or invalid.
HexHandle pillow_partner(const HexTopology& t, HexHandle h) {
  std::array<HexHandle, 6> across{};
  for (int f = 0; f < 6; ++f) across[f] = t.other_hex(t.hex_quads(h)[f], h);
  for (HexHandle x : across)
    if (x.is_valid() && std::count(across.begin(), across.end(), x) >= 5) return x;
  return {};
}

// Each add_* lists candidates; with `checked` only those whose check_* passes. Cheap filters on
// preconditions that the checks would refuse anyway (no hex, both on the boundary, a shared hex) come first.
void add_ap_moves(const HexMesh& mesh, std::vector<Move>& out, bool checked) {
  const HexTopology& t = mesh.topology();
  for (QuadHandle q : t.quads())
    if (t.num_quad_hexes(q) > 0 && (!checked || passes([&] { check_atomic_pillow(mesh, q); })))
      out.push_back({MoveKind::ap, {q.index()}});
  for (HexHandle h : t.hexes()) {
    const HexHandle partner = pillow_partner(t, h);
    if (!partner.is_valid() || partner < h) continue;
    if (!checked || passes([&] { check_atomic_pillow_inverse(mesh, h); }))
      out.push_back({MoveKind::ap_inverse, {h.index()}});
  }
}

// The inner quad of a face shrink has 4 edges each on exactly 3 quads' worth of hexes: 3 hexes around it.
bool may_be_inner_quad(const HexTopology& t, QuadHandle q) {
  for (EdgeHandle e : t.quad_edges(q))
    if (t.edge_valence(e) != 3) return false;
  return true;
}

void add_fs_moves(const HexMesh& mesh, std::vector<Move>& out, bool checked) {
  const HexTopology& t = mesh.topology();
  for (QuadHandle q : t.quads()) {
    if (t.num_quad_hexes(q) != 2) continue;
    const auto hexes = t.quad_hexes(q);
    if (hexes[0] != hexes[1] && (!checked || passes([&] { check_face_shrink(mesh, q); })))
      out.push_back({MoveKind::fs, {q.index()}});
    if (may_be_inner_quad(t, q) && (!checked || passes([&] { check_face_shrink_inverse(mesh, q); })))
      out.push_back({MoveKind::fs_inverse, {q.index()}});
  }
}

void add_oc_moves(const HexMesh& mesh, std::vector<Move>& out, bool checked) {
  const HexTopology& t = mesh.topology();
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
  for (EdgeHandle e : t.edges()) {
    const std::vector<QuadHandle> quads = t.quads_at_edge(e).to_vector();
    for (QuadHandle a : quads)
      for (QuadHandle b : quads) {
        if (a == b || !seen.insert({a.index(), b.index()}).second) continue;
        if (t.num_quad_hexes(a) == 1 && t.num_quad_hexes(b) == 1) continue;  // both-on-boundary
        const int k = shared_edge_count(t, a, b);
        if (k == 4 || quads_share_a_hex(t, a, b)) continue;  // quads-share-all-edges, quads-share-a-hex
        if (!checked || passes([&] { check_open_collapse(mesh, a, b); }))
          out.push_back({MoveKind::oc, {a.index(), b.index()}, 0, k});
      }
  }
}

// Patch OCs on the 2+2 candidates (ops/open_collapse_candidates.h).
void add_patch_moves(const HexMesh& mesh, std::vector<Move>& out, bool checked) {
  for (const OpenCollapsePatch& patch : two_by_two_patch_candidates(mesh.topology()))
    if (!checked || passes([&] { check_open_collapse_patch(mesh, patch); }))
      out.push_back({MoveKind::oc_patch,
                     {patch.kept[0].index(), patch.kept[1].index(), patch.merged[0].index(), patch.merged[1].index()},
                     2, 0});
}

}  // namespace

OperationSet OperationSet::parse(const std::string& list) {
  OperationSet set{false, false, false, false};
  std::istringstream in(list);
  std::string name;
  bool any = false;
  while (std::getline(in, name, ',')) {
    if (name == "ap") set.ap = true;
    else if (name == "fs") set.fs = true;
    else if (name == "oc") set.oc = true;
    else if (name == "oc-patch") set.oc_patch = true;
    else throw std::invalid_argument("unknown operation '" + name + "' (use ap, fs, oc, oc-patch)");
    any = true;
  }
  if (!any) throw std::invalid_argument("empty operation list (use ap, fs, oc, oc-patch)");
  return set;
}

std::string OperationSet::to_string() const {
  std::string out;
  auto add = [&](bool on, const char* name) {
    if (!on) return;
    if (!out.empty()) out += ",";
    out += name;
  };
  add(ap, "ap");
  add(fs, "fs");
  add(oc, "oc");
  add(oc_patch, "oc-patch");
  return out;
}

int OperationSet::max_oc_vertex_change() const {
  // Two-quad OC: -2, 0 or +2. A patch whose merged group has n quads changes the vertex count by
  // |inner path vertices| - |rim vertices of B off the path|, at most |vertices of B| - 2 <= 2n in size.
  if (oc_patch) return 4;
  return oc ? 2 : 0;
}

namespace {

std::vector<Move> moves_of(const HexMesh& mesh, const OperationSet& set, bool checked) {
  std::vector<Move> out;
  if (set.ap) add_ap_moves(mesh, out, checked);
  if (set.fs) add_fs_moves(mesh, out, checked);
  if (set.oc) add_oc_moves(mesh, out, checked);
  if (set.oc_patch) add_patch_moves(mesh, out, checked);
  return out;
}

}  // namespace

std::vector<Move> legal_moves(const HexMesh& mesh, const OperationSet& set) { return moves_of(mesh, set, true); }

void for_each_successor(const HexMesh& mesh, const OperationSet& set,
                        const std::function<void(const Move&, const HexMesh&)>& visit) {
  // A refused operation leaves the mesh exactly as it was (all-or-nothing), so one scratch copy serves
  // until an operation succeeds; each operation's own checks run once, inside it.
  std::optional<HexMesh> scratch;
  for (const Move& move : moves_of(mesh, set, false)) {
    if (!scratch) scratch.emplace(mesh);
    try {
      apply_move(*scratch, move);
    } catch (const OperationError&) {
      continue;
    }
    visit(move, *scratch);
    scratch.reset();
  }
}

void apply_move(HexMesh& mesh, const Move& move) {
  const std::size_t needed = move.kind == MoveKind::oc ? 2 : move.kind == MoveKind::oc_patch ? 2 : 1;
  if (move.handles.size() < needed || (move.kind == MoveKind::oc_patch && (move.kept == 0 || move.kept >= move.handles.size())))
    throw OperationError("apply-move", "move-handles",
                         "the move names " + std::to_string(move.handles.size()) + " entities (" +
                             std::to_string(move.kept) + " kept); its kind needs " +
                             (move.kind == MoveKind::oc_patch ? "a quad in each group" : std::to_string(needed)));
  auto quad = [&](std::size_t i) { return QuadHandle(move.handles.at(i)); };
  switch (move.kind) {
    case MoveKind::ap: atomic_pillow(mesh, quad(0)); return;
    case MoveKind::ap_inverse: atomic_pillow_inverse(mesh, HexHandle(move.handles.at(0))); return;
    case MoveKind::fs: face_shrink(mesh, quad(0)); return;
    case MoveKind::fs_inverse: face_shrink_inverse(mesh, quad(0)); return;
    case MoveKind::oc: open_collapse(mesh, quad(0), quad(1)); return;
    case MoveKind::oc_patch: {
      OpenCollapsePatch patch;
      for (std::size_t i = 0; i < move.handles.size(); ++i)
        (i < move.kept ? patch.kept : patch.merged).push_back(quad(i));
      open_collapse_patch(mesh, patch);
      return;
    }
  }
}

std::string script_line(const Move& move) {
  auto quads = [&](std::size_t from, std::size_t to) {
    std::string s;
    for (std::size_t i = from; i < to; ++i) s += " quad:" + std::to_string(move.handles[i]);
    return s;
  };
  switch (move.kind) {
    case MoveKind::ap: return "ap" + quads(0, 1);
    case MoveKind::ap_inverse: return "ap-inverse hex:" + std::to_string(move.handles.at(0));
    case MoveKind::fs: return "fs" + quads(0, 1);
    case MoveKind::fs_inverse: return "fs-inverse" + quads(0, 1);
    case MoveKind::oc: return "oc" + quads(0, 2);
    case MoveKind::oc_patch: return "oc-patch" + quads(0, move.kept) + " /" + quads(move.kept, move.handles.size());
  }
  return {};
}

std::string move_name(const Move& move) {
  switch (move.kind) {
    case MoveKind::ap: return "AP";
    case MoveKind::ap_inverse: return "AP^-1";
    case MoveKind::fs: return "FS";
    case MoveKind::fs_inverse: return "FS^-1";
    case MoveKind::oc: return "OC" + std::to_string(move.shared_edges);
    case MoveKind::oc_patch:
      return "OC patch (" + std::to_string(move.kept) + "+" + std::to_string(move.handles.size() - move.kept) + ")";
  }
  return {};
}

}  // namespace hexdual
