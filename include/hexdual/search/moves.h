// Moves of a composition search: every legal dual operation from a mesh state, as data.
//
// A Move names one operation and its entities by handle: AP on a quad, AP^-1 on a pillow (by its lower hex),
// FS on an interior quad, FS^-1 on an inner quad, the two-quad OC on an ordered pair of quads sharing 1, 2 or
// 3 consecutive edges (the second merges into the first; 3 shared edges is the OC3 that undoes an OC1), and
// the patch OC of section 4.3 on two groups of 2 adjacent quads. legal_moves lists every move whose check_*
// passes, so each one applies; the operations' own preconditions decide, nothing is second-guessed here.
// Handles are deterministic: replaying the same moves on a copy of the same mesh gives the same handles, so
// a move list is an `hexdual apply --script` valid on the mesh as read from its file (script_line).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hexdual/mesh/hex_mesh.h"

namespace hexdual {

enum class MoveKind : std::uint8_t { ap, ap_inverse, fs, fs_inverse, oc, oc_patch };

/// Which operations a search may use (each with its inverse).
struct OperationSet {
  bool ap = true;        ///< AP and AP^-1
  bool fs = true;        ///< FS and FS^-1
  bool oc = true;        ///< two-quad OC, k = 1, 2, 3 (OC3 is OC1's inverse, OC2 its own)
  bool oc_patch = false; ///< patch OC on two groups of 2 adjacent quads (its inverse is of the same form)

  /// Parses a comma-separated list of ap, fs, oc, oc-patch; throws std::invalid_argument naming a bad one.
  static OperationSet parse(const std::string& list);
  /// The list back as text, e.g. "ap,fs,oc".
  [[nodiscard]] std::string to_string() const;
  /// The largest change in the vertex count one OC of the set can make (0 without OC).
  [[nodiscard]] int max_oc_vertex_change() const;
};

struct Move {
  MoveKind kind = MoveKind::ap;
  std::vector<std::uint32_t> handles;  ///< quads (hex for ap_inverse); oc_patch: kept quads, then merged
  std::uint32_t kept = 0;              ///< oc_patch: how many of `handles` are kept
  int shared_edges = 0;                ///< oc: k, the number of edges the two quads share
  friend bool operator==(const Move&, const Move&) = default;
};

/// Every legal move of `set` from `mesh`, in a deterministic order.
[[nodiscard]] std::vector<Move> legal_moves(const HexMesh& mesh, const OperationSet& set);

/// Calls visit(move, result) for every legal move of `set` from `mesh`, in legal_moves' order: the same
/// moves, found by applying each candidate to a copy (the operation's checks run once, inside it).
void for_each_successor(const HexMesh& mesh, const OperationSet& set,
                        const std::function<void(const Move&, const HexMesh&)>& visit);

/// Applies the move (all-or-nothing; throws OperationError when it is not legal, "move-handles" when it
/// names too few entities for its kind).
void apply_move(HexMesh& mesh, const Move& move);

/// The move as an `hexdual apply` script line, e.g. "oc quad:3 quad:17" or "ap-inverse hex:4".
[[nodiscard]] std::string script_line(const Move& move);

/// A short description: "OC1", "AP", "FS^-1", "OC patch (2+2)".
[[nodiscard]] std::string move_name(const Move& move);

}  // namespace hexdual
