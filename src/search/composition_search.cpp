#include "hexdual/search/composition_search.h"

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/search/boundary_labels.h"
#include "hexdual/search/canonical_form.h"

namespace hexdual {
namespace {

// A canonical word packed into bytes (a map key): numbers as even varints, new-entity letters as odd ones.
std::string pack(const CanonicalForm& form) {
  std::string out;
  out.reserve(form.word.size() + 8);
  for (std::uint32_t letter : form.word) {
    std::uint64_t v = letter >= 0x80000000U ? (std::uint64_t{letter - 0x80000000U} << 1) | 1U : std::uint64_t{letter} << 1;
    while (v >= 0x80) {
      out.push_back(static_cast<char>((v & 0x7F) | 0x80));
      v >>= 7;
    }
    out.push_back(static_cast<char>(v));
  }
  return out;
}

struct Node {
  std::uint32_t parent = 0;
  std::uint32_t depth = 0;
  Move move;
  const std::string* key = nullptr;
};

// One end of the bidirectional search: a tree of states rooted at a mesh.
struct Tree {
  const HexMesh* root = nullptr;
  long target_vertices = 0, target_hexes = 0;  // the other end's counts, for the bound
  std::vector<Node> nodes;
  std::unordered_map<std::string, std::uint32_t> index;
  std::size_t frontier_begin = 0;  // nodes[frontier_begin..] are the deepest layer
  int depth = 0;

  [[nodiscard]] std::size_t frontier_size() const { return nodes.size() - frontier_begin; }

  [[nodiscard]] std::vector<Move> path_to(std::uint32_t n) const {
    std::vector<Move> moves;
    for (; n != 0; n = nodes[n].parent) moves.push_back(nodes[n].move);
    return {moves.rbegin(), moves.rend()};
  }

  [[nodiscard]] HexMesh mesh_of(std::uint32_t n) const { return replay(*root, path_to(n)); }
};

class Search {
 public:
  Search(const HexMesh& a, const HexMesh& b, const CompositionSearchOptions& options)
      : a_(a), b_(b), options_(options), labelling_(a, options.tolerance) {}

  CompositionResult run() {
    const auto start = std::chrono::steady_clock::now();
    forward_.root = &a_;
    backward_.root = &b_;
    forward_.target_vertices = static_cast<long>(b_.topology().num_vertices());
    forward_.target_hexes = static_cast<long>(b_.topology().num_hexes());
    backward_.target_vertices = static_cast<long>(a_.topology().num_vertices());
    backward_.target_hexes = static_cast<long>(a_.topology().num_hexes());
    add_root(forward_, a_);
    add_root(backward_, b_);
    std::optional<std::pair<std::uint32_t, std::uint32_t>> meeting;  // (forward node, backward node)
    if (const auto it = backward_.index.find(*forward_.nodes[0].key); it != backward_.index.end())
      meeting = std::pair{0U, it->second};
    while (!meeting && forward_.depth + backward_.depth < options_.max_depth) {
      if (forward_.frontier_size() == 0 || backward_.frontier_size() == 0) break;
      const bool go_forward = forward_.frontier_size() <= backward_.frontier_size();
      meeting = expand(go_forward ? forward_ : backward_, go_forward ? backward_ : forward_, go_forward);
    }
    CompositionResult result;
    if (meeting) {
      result.found = true;
      result.moves = reconstruct(meeting->first, meeting->second);
    } else {
      result.exhausted_depth = options_.max_depth;
    }
    result.forward_states = forward_.nodes.size();
    result.backward_states = backward_.nodes.size();
    result.moves_applied = moves_applied_;
    result.pruned = pruned_;
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }

 private:
  std::string key_of(const HexMesh& mesh) { return pack(former_(mesh.topology(), labelling_.labels(mesh))); }

  void add_root(Tree& tree, const HexMesh& mesh) {
    const auto [it, inserted] = tree.index.emplace(key_of(mesh), 0U);
    tree.nodes.push_back({0, 0, {}, &it->first});
  }

  // Expands the deepest layer of `tree`; returns the meeting (forward node, backward node) if one is made.
  std::optional<std::pair<std::uint32_t, std::uint32_t>> expand(Tree& tree, const Tree& other, bool forward) {
    const std::size_t begin = tree.frontier_begin;
    const std::size_t end = tree.nodes.size();
    const int depth = tree.depth + 1;
    std::optional<std::pair<std::uint32_t, std::uint32_t>> meeting;
    for (std::size_t n = begin; n < end && !meeting; ++n) {
      const HexMesh mesh = tree.mesh_of(static_cast<std::uint32_t>(n));
      const double within = static_cast<double>(n - begin) / static_cast<double>(end - begin);
      for_each_successor(mesh, options_.operations, [&](const Move& move, const HexMesh& next) {
        if (meeting) return;
        ++moves_applied_;
        if (options_.progress && std::chrono::steady_clock::now() - last_report_ >= options_.progress_interval)
          report(tree, depth, forward, within);
        const auto bound = count_lower_bound(static_cast<long>(next.topology().num_vertices()),
                                             static_cast<long>(next.topology().num_hexes()), tree.target_vertices,
                                             tree.target_hexes, options_.operations);
        if (!bound || depth + *bound > options_.max_depth) {
          ++pruned_;
          return;
        }
        auto [it, inserted] = tree.index.emplace(key_of(next), static_cast<std::uint32_t>(tree.nodes.size()));
        if (!inserted) return;
        tree.nodes.push_back({static_cast<std::uint32_t>(n), static_cast<std::uint32_t>(depth), move, &it->first});
        if (forward_.nodes.size() + backward_.nodes.size() > options_.max_states)
          throw std::length_error("composition search: more than " + std::to_string(options_.max_states) +
                                  " states (the most allowed); search less deep or with fewer operations");
        if (const auto hit = other.index.find(it->first); hit != other.index.end()) {
          const auto mine = static_cast<std::uint32_t>(tree.nodes.size() - 1);
          meeting = forward ? std::pair{mine, hit->second} : std::pair{hit->second, mine};
        }
      });
      report(tree, depth, forward, static_cast<double>(n - begin + 1) / static_cast<double>(end - begin));
    }
    if (meeting) return meeting;
    tree.frontier_begin = end;
    tree.depth = depth;
    return std::nullopt;
  }

  void report(const Tree& tree, int depth, bool forward, double within) {
    if (!options_.progress) return;
    SearchProgress p;
    p.forward_depth = forward ? depth - 1 : forward_.depth;
    p.backward_depth = forward ? backward_.depth : depth - 1;
    p.states = forward_.nodes.size() + backward_.nodes.size();
    p.moves = moves_applied_;
    p.fraction = (p.forward_depth + p.backward_depth + within) / std::max(1, options_.max_depth);
    (void)tree;
    last_report_ = std::chrono::steady_clock::now();
    options_.progress(p);
  }

  // Forward moves to the meeting state, then each step back to B re-derived as a forward move.
  std::vector<Move> reconstruct(std::uint32_t forward_node, std::uint32_t backward_node) {
    std::vector<Move> moves = forward_.path_to(forward_node);
    HexMesh current = replay(a_, moves);
    for (std::uint32_t n = backward_node; n != 0;) {
      const std::uint32_t parent = backward_.nodes[n].parent;
      const std::string& target = *backward_.nodes[parent].key;
      std::optional<Move> step;
      for_each_successor(current, options_.operations, [&](const Move& move, const HexMesh& next) {
        if (!step && key_of(next) == target) step = move;
      });
      const bool stepped = step.has_value();
      if (stepped) {
        apply_move(current, *step);
        moves.push_back(*step);
      }
      if (!stepped)
        throw std::logic_error("composition search: a backward step (" + move_name(backward_.nodes[n].move) +
                               ") has no forward move of the set that undoes it");
      n = parent;
    }
    if (!find_isomorphism_fixing_boundary(current, b_, options_.tolerance))
      throw std::logic_error("composition search: the reconstructed sequence does not end isomorphic to B");
    return moves;
  }

  const HexMesh& a_;
  const HexMesh& b_;
  const CompositionSearchOptions& options_;
  BoundaryLabelling labelling_;
  CanonicalFormer former_;
  Tree forward_, backward_;
  std::size_t moves_applied_ = 0;
  std::size_t pruned_ = 0;
  std::chrono::steady_clock::time_point last_report_ = std::chrono::steady_clock::now();
};

long ceil_div(long x, long d) { return (x + d - 1) / d; }

}  // namespace

std::optional<int> count_lower_bound(long vertices_from, long hexes_from, long vertices_to, long hexes_to,
                                     const OperationSet& set) {
  const long dh = hexes_to - hexes_from;
  const long dv = vertices_to - vertices_from;
  const long oc_step = set.max_oc_vertex_change();
  std::optional<int> best;
  // dh = 2a + 4f; dv = 4a + 4f + r, r a sum of OC vertex changes (each even, at most oc_step in size).
  if (dh % 2 != 0) return std::nullopt;
  const long span = std::labs(dh) / 2 + std::labs(dv) + 4;
  for (long f = -span; f <= span; ++f) {
    if (f != 0 && !set.fs) continue;
    const long twice_a = dh - 4 * f;
    const long a = twice_a / 2;
    if (a != 0 && !set.ap) continue;
    const long r = dv - 4 * a - 4 * f;
    long oc_ops = 0;
    if (r != 0) {
      if (oc_step == 0 || r % 2 != 0) continue;
      oc_ops = ceil_div(std::labs(r), oc_step);
    }
    const long total = std::labs(a) + std::labs(f) + oc_ops;
    if (!best || total < *best) best = static_cast<int>(total);
  }
  return best;
}

HexMesh replay(const HexMesh& a, const std::vector<Move>& moves) {
  HexMesh mesh = a;
  for (const Move& move : moves) apply_move(mesh, move);
  return mesh;
}

CompositionResult find_composition(const HexMesh& a, const HexMesh& b, const CompositionSearchOptions& options) {
  if (!pair_boundary_vertices(a, b, options.tolerance))
    throw std::invalid_argument("A and B do not have the same boundary: " +
                                boundary_pairing_problem(a, b, options.tolerance));
  return Search(a, b, options).run();
}

}  // namespace hexdual
