#include "hexdual/ops/extract_sheet.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "hexdual/ops/all_or_nothing.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/topology/sheet_edges.h"

namespace hexdual {

namespace {

constexpr const char* op_name = "extract-sheet";

// Entities of one kind that a plan meets, each numbered in the order met, with a union-find over them.
template <class H>
class LocalClasses {
 public:
  /// The entity's number, given when it is first met.
  std::size_t id(H h) {
    const auto [at, added] = number_.try_emplace(h.index(), entities_.size());
    if (added) {
      entities_.push_back(h);
      parent_.push_back(parent_.size());
    }
    return at->second;
  }
  std::size_t root(std::size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) { parent_[root(a)] = root(b); }
  [[nodiscard]] const std::vector<H>& entities() const { return entities_; }

 private:
  std::vector<H> entities_;
  std::unordered_map<std::uint32_t, std::size_t> number_;
  std::vector<std::size_t> parent_;
};

// Entities of one kind that merge into one: the survivor kept as it is (when one is already on the merged
// vertices), or one made.
template <class H, std::size_t N>
struct MergeClass {
  std::array<VertexHandle, N> vertices;  // merged; for quads in the cyclic order of the first member
  std::vector<H> members;
  H kept;  // a member already on `vertices` (with kept edges, for a quad), else invalid
  H made;  // set when the plan is carried out
  H result() const { return kept.is_valid() ? kept : made; }
};

struct ExtractionPlan {
  std::vector<EdgeHandle> sheet_edges;
  std::unordered_set<std::uint32_t> is_sheet_edge, is_side_quad, is_sheet_hex;
  std::vector<QuadHandle> side_quads;
  std::vector<HexHandle> sheet_hexes;
  std::unordered_map<std::uint32_t, VertexHandle> merged_into;  // every vertex of a sheet edge -> its class's survivor
  struct Survivor {
    VertexHandle vertex;
    Vec3 position;
    int label;
    std::vector<VertexHandle> members;  // the class, the survivor among them
  };
  std::vector<Survivor> survivors;  // one per class, with its place and label
  std::vector<VertexHandle> removed;
  std::vector<MergeClass<EdgeHandle, 2>> edge_classes;
  std::unordered_map<std::uint32_t, std::size_t> edge_class_of;
  std::vector<MergeClass<QuadHandle, 4>> quad_classes;
  std::unordered_map<std::uint32_t, std::size_t> quad_class_of;
  std::vector<HexHandle> rebuilt;  // hexes outside the sheet that are re-created
  // A labelled side quad that shrinks to an edge, and a quad beside it with its label, which the label's
  // region keeps (so that the label is not reported lost).
  std::vector<std::pair<QuadHandle, QuadHandle>> side_label_kept_by;

  VertexHandle merged(VertexHandle v) const {
    const auto found = merged_into.find(v.index());
    return found == merged_into.end() ? v : found->second;
  }
};

// The sheet's edges, side quads and hexes, checked not to cross themselves.
void find_sheet(const HexTopology& t, EdgeHandle start, ExtractionPlan& plan) {
  plan.sheet_edges = sheet_edges(t, start);
  for (EdgeHandle e : plan.sheet_edges) plan.is_sheet_edge.insert(e.index());
  for (EdgeHandle e : plan.sheet_edges)
    for (QuadHandle q : t.quads_at_edge(e))
      if (plan.is_side_quad.insert(q.index()).second) plan.side_quads.push_back(q);
  for (QuadHandle q : plan.side_quads) {
    const auto edges = t.quad_edges(q);
    if (std::all_of(edges.begin(), edges.end(), [&](EdgeHandle e) { return plan.is_sheet_edge.contains(e.index()); }))
      throw OperationError(op_name, "sheet-not-self-intersecting",
                           "the sheet crosses itself at " + entity_name("quad", q) + " (all 4 of its edges are the sheet's)");
    for (HexHandle h : t.quad_hexes(q))
      if (h.is_valid() && plan.is_sheet_hex.insert(h.index()).second) plan.sheet_hexes.push_back(h);
  }
  for (HexHandle h : plan.sheet_hexes) {
    std::unordered_set<std::uint32_t> edges;
    for (QuadHandle q : t.hex_quads(h))
      for (EdgeHandle e : t.quad_edges(q))
        if (plan.is_sheet_edge.contains(e.index())) edges.insert(e.index());
    if (edges.size() != 4)
      throw OperationError(op_name, "sheet-not-self-intersecting",
                           "the sheet crosses itself in " + entity_name("hex", h) + " (" + std::to_string(edges.size()) +
                               " of its edges are the sheet's, not 4)");
  }
}

// How many independent directions the boundary faces at v face: 0 inside the mesh, 1 on a smooth or flat
// part of the boundary, 2 on a feature edge (a rim), 3 at a corner. The eigenvalues of the sum of n n^T over
// the faces' unit normals n count the directions that hold a tenth of them.
int boundary_rank(const HexMesh& mesh, VertexHandle v) {
  const HexTopology& t = mesh.topology();
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  std::unordered_set<std::uint32_t> seen;
  int faces = 0;
  for (EdgeHandle e : t.edges_at_vertex(v))
    for (QuadHandle q : t.quads_at_edge(e)) {
      if (!t.is_boundary(q) || !seen.insert(q.index()).second) continue;
      const auto c = t.quad_vertices(q);
      const Vec3 n = (mesh.position(c[2]) - mesh.position(c[0])).cross(mesh.position(c[3]) - mesh.position(c[1]));
      if (n.norm() == 0.0) continue;
      spread += n.normalized() * n.normalized().transpose();
      ++faces;
    }
  if (faces == 0) return seen.empty() ? 0 : 1;
  const Eigen::Vector3d eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(spread).eigenvalues();
  return static_cast<int>((eigenvalues.array() > 0.1 * faces).count());
}

// The classes of vertices the sheet's edges join, each a tree, and where each merged vertex goes.
void merge_vertices(const HexMesh& mesh, ExtractionPlan& plan) {
  const HexTopology& t = mesh.topology();
  LocalClasses<VertexHandle> classes;
  for (EdgeHandle e : plan.sheet_edges) {
    const std::size_t a = classes.id(t.edge_vertices(e)[0]);
    const std::size_t b = classes.id(t.edge_vertices(e)[1]);
    if (classes.root(a) == classes.root(b))
      throw OperationError(op_name, "sheet-edges-form-no-cycle",
                           "the sheet's edges form a cycle through " + entity_name("edge", e) + ": it would collapse a loop");
    classes.join(a, b);
  }
  std::map<std::size_t, std::vector<VertexHandle>> members;
  for (std::size_t i = 0; i < classes.entities().size(); ++i) members[classes.root(i)].push_back(classes.entities()[i]);
  // A class merges where its members on the most constrained part of the boundary are (their mean), so that
  // a face stays flat and a rim or corner stays where it is; a class inside the mesh at its mean. The
  // survivor is the lowest of those members; it takes their label (a node set's), else any member's.
  for (const auto& [root, group] : members) {
    std::vector<int> rank;
    for (VertexHandle v : group) rank.push_back(boundary_rank(mesh, v));
    const int top = *std::max_element(rank.begin(), rank.end());
    std::vector<VertexHandle> placed;
    for (std::size_t i = 0; i < group.size(); ++i)
      if (rank[i] == top) placed.push_back(group[i]);
    Vec3 position = Vec3::Zero();
    for (VertexHandle v : placed) position += mesh.position(v) / static_cast<double>(placed.size());
    const VertexHandle survivor = *std::min_element(placed.begin(), placed.end());
    int label = 0;
    for (VertexHandle v : placed) label = label != 0 ? label : mesh.vertex_label(v);
    for (VertexHandle v : group) label = label != 0 ? label : mesh.vertex_label(v);
    plan.survivors.push_back({survivor, position, label, group});
    for (VertexHandle v : group) {
      plan.merged_into[v.index()] = survivor;
      if (v != survivor) plan.removed.push_back(v);
    }
  }
}

template <std::size_t N>
std::array<VertexHandle, N> merged_vertices(const ExtractionPlan& plan, std::array<VertexHandle, N> vertices,
                                            const char* kind, std::uint32_t index) {
  for (VertexHandle& v : vertices) v = plan.merged(v);
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (vertices[i] == vertices[j])
        throw OperationError(op_name, "nothing-else-collapses",
                             std::string(kind) + " " + std::to_string(index) +
                                 " would collapse: two of its vertices merge (the sheet passes it twice)");
  return vertices;
}

// One MergeClass per class of `classes`, in the order met. `merge(h)` gives h's merged vertices and whether
// h is already on them (then it is the class's survivor, if none was found before it).
template <class H, std::size_t N, class Merge>
void gather(LocalClasses<H>& classes, std::vector<MergeClass<H, N>>& out,
            std::unordered_map<std::uint32_t, std::size_t>& class_of, Merge merge) {
  std::map<std::size_t, std::size_t> class_of_root;
  for (std::size_t i = 0; i < classes.entities().size(); ++i) {
    const H h = classes.entities()[i];
    const auto [merged, unchanged] = merge(h);
    const auto [at, added] = class_of_root.try_emplace(classes.root(i), out.size());
    if (added) out.push_back({merged, {}, H(), H()});
    MergeClass<H, N>& c = out[at->second];
    c.members.push_back(h);
    if (!c.kept.is_valid() && unchanged) c.kept = h;
    class_of[h.index()] = at->second;
  }
}

// The edges outside the sheet that change: on a removed vertex, or merged with one across a side quad.
void merge_edges(const HexTopology& t, ExtractionPlan& plan) {
  LocalClasses<EdgeHandle> classes;
  for (VertexHandle v : plan.removed)
    for (EdgeHandle e : t.edges_at_vertex(v))
      if (!plan.is_sheet_edge.contains(e.index())) (void)classes.id(e);
  for (QuadHandle q : plan.side_quads) {
    std::vector<std::size_t> across;
    for (EdgeHandle e : t.quad_edges(q))
      if (!plan.is_sheet_edge.contains(e.index())) across.push_back(classes.id(e));
    classes.join(across[0], across[1]);
  }
  gather(classes, plan.edge_classes, plan.edge_class_of, [&](EdgeHandle e) {
    const auto ends = t.edge_vertices(e);
    const auto merged = merged_vertices<2>(plan, {ends[0], ends[1]}, "edge", e.index());
    return std::pair{merged, merged[0] == ends[0] && merged[1] == ends[1]};
  });
}

// The quads outside the sheet that change: on a changed edge, or a cap merged with the other cap.
void merge_quads(const HexTopology& t, ExtractionPlan& plan) {
  LocalClasses<QuadHandle> classes;
  for (const auto& c : plan.edge_classes)
    for (EdgeHandle e : c.members)
      for (QuadHandle q : t.quads_at_edge(e))
        if (!plan.is_side_quad.contains(q.index())) (void)classes.id(q);
  for (HexHandle h : plan.sheet_hexes) {
    std::vector<std::size_t> caps;
    for (QuadHandle q : t.hex_quads(h))
      if (!plan.is_side_quad.contains(q.index())) caps.push_back(classes.id(q));
    classes.join(caps[0], caps[1]);
  }
  gather(classes, plan.quad_classes, plan.quad_class_of, [&](QuadHandle q) {
    const auto merged = merged_vertices<4>(plan, t.quad_vertices(q), "quad", q.index());
    const auto edges = t.quad_edges(q);
    const bool unchanged = merged == t.quad_vertices(q) && std::all_of(edges.begin(), edges.end(), [&](EdgeHandle e) {
      const auto in = plan.edge_class_of.find(e.index());
      return in == plan.edge_class_of.end() || plan.edge_classes[in->second].kept == e;
    });
    return std::pair{merged, unchanged};
  });
}

// Each merged edge and quad: one entity with one or two hexes (a quad) or some quad (an edge) left, and
// none landing on another's vertices.
void check_merges(const HexTopology& t, const ExtractionPlan& plan) {
  std::map<std::array<std::uint32_t, 2>, std::size_t> edge_at;
  for (const auto& c : plan.edge_classes) {
    std::array<std::uint32_t, 2> key{c.vertices[0].index(), c.vertices[1].index()};
    std::sort(key.begin(), key.end());
    if (!edge_at.try_emplace(key, 0).second)
      throw OperationError(op_name, "nothing-else-merges",
                           "two edges would land on vertices " + std::to_string(key[0]) + " and " + std::to_string(key[1]));
    bool has_quad = false;
    for (EdgeHandle e : c.members)
      for (QuadHandle q : t.quads_at_edge(e)) has_quad |= !plan.is_side_quad.contains(q.index());
    if (!has_quad)
      throw OperationError(op_name, "sheet-leaves-entities",
                           entity_name("edge", c.members.front()) + " and the edges merging with it would be on no quad");
  }
  // An edge outside the classes that already joins a merged pair's vertices.
  for (const auto& c : plan.edge_classes)
    for (EdgeHandle e : t.edges_at_vertex(c.vertices[0])) {
      const auto ends = t.edge_vertices(e);
      const VertexHandle other = ends[0] == c.vertices[0] ? ends[1] : ends[0];
      if (other == c.vertices[1] && !plan.edge_class_of.contains(e.index()) && !plan.is_sheet_edge.contains(e.index()))
        throw OperationError(op_name, "nothing-else-merges",
                             entity_name("edge", c.members.front()) + " would land on " + entity_name("edge", e));
    }
  std::map<std::array<std::uint32_t, 4>, std::size_t> quad_at;
  for (const auto& c : plan.quad_classes) {
    std::array<std::uint32_t, 4> key;
    for (int i = 0; i < 4; ++i) key[i] = c.vertices[i].index();
    std::sort(key.begin(), key.end());
    if (!quad_at.try_emplace(key, 0).second)
      throw OperationError(op_name, "nothing-else-merges",
                           entity_name("quad", c.members.front()) + " and another quad would land on the same 4 vertices");
    if (!c.kept.is_valid())  // a quad outside the classes already on the merged vertices
      for (EdgeHandle e : t.edges_at_vertex(c.vertices[0]))
        for (QuadHandle q : t.quads_at_edge(e)) {
          std::array<std::uint32_t, 4> other;
          for (int i = 0; i < 4; ++i) other[i] = t.quad_vertex(q, i).index();
          std::sort(other.begin(), other.end());
          if (other == key && !plan.quad_class_of.contains(q.index()) && !plan.is_side_quad.contains(q.index()))
            throw OperationError(op_name, "nothing-else-merges",
                                 entity_name("quad", c.members.front()) + " would land on " + entity_name("quad", q));
        }
    int hexes = 0;
    for (QuadHandle q : c.members)
      for (HexHandle h : t.quad_hexes(q)) hexes += h.is_valid() && !plan.is_sheet_hex.contains(h.index());
    if (hexes == 0 || hexes > 2)
      throw OperationError(op_name, "sheet-leaves-entities",
                           entity_name("quad", c.members.front()) + " and the quads merging with it would be on " +
                               std::to_string(hexes) + " hexes");
  }
}

// A quad outside the sheet on an edge that labelled side quad `side` shrinks to, with the same label; or
// none (then the label's region shrinks away with the side quad, and the label is lost).
QuadHandle quad_beside_with_its_label(const HexMesh& mesh, const ExtractionPlan& plan, QuadHandle side) {
  const HexTopology& t = mesh.topology();
  const int label = mesh.quad_label(side);
  if (label == 0) return QuadHandle();
  for (EdgeHandle e : t.quad_edges(side)) {
    if (plan.is_sheet_edge.contains(e.index())) continue;
    for (EdgeHandle merged : plan.edge_classes[plan.edge_class_of.at(e.index())].members)
      for (QuadHandle q : t.quads_at_edge(merged))
        if (!plan.is_side_quad.contains(q.index()) && mesh.quad_label(q) == label) return q;
  }
  return QuadHandle();
}

// The mesh after the plan, around one merged vertex, without editing: each hex there with its corners and
// faces as they will be, each face and edge by what it will be (a class of the plan, or itself).
class MergedStar {
 public:
  MergedStar(const HexTopology& t, const ExtractionPlan& plan, const ExtractionPlan::Survivor& survivor)
      : t_(t), plan_(plan), v_(survivor.vertex) {
    std::unordered_set<std::uint32_t> seen;
    for (VertexHandle m : survivor.members)
      for (HexHandle h : t.hexes_at_vertex(m))
        if (!plan.is_sheet_hex.contains(h.index()) && seen.insert(h.index()).second) add_hex(h);
  }

  // Why the star is not a ball (or half-ball) around the vertex, a single fan or cycle around each of its
  // edges, with every two hexes meeting in one cell; "" when it is.
  [[nodiscard]] std::string problem() const {
    if (hexes_.empty()) return "no hex is left at it";
    std::vector<std::size_t> parent(hexes_.size());
    std::iota(parent.begin(), parent.end(), 0);
    const auto root = [&](std::size_t i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    std::map<std::uint64_t, std::vector<std::size_t>> hexes_on_quad;  // faces at v
    std::set<std::uint64_t> edges;                                    // edges at v
    for (std::size_t i = 0; i < hexes_.size(); ++i)
      for (const Face& f : hexes_[i].faces) {
        if (!contains(f.vertices, v_)) continue;
        hexes_on_quad[f.id].push_back(i);
        for (const Side& e : f.sides)
          if (e.ends[0] == v_ || e.ends[1] == v_) edges.insert(e.id);
      }
    bool boundary = false;
    for (const auto& [quad, on] : hexes_on_quad) {
      if (on.size() > 2) return "a face at it would be on " + std::to_string(on.size()) + " hexes";
      boundary |= on.size() == 1;
      if (on.size() == 2) parent[root(on[0])] = root(on[1]);
    }
    for (std::size_t i = 0; i < hexes_.size(); ++i)
      if (root(i) != root(0)) return "its hexes would fall into pieces that meet only at it";
    const long euler = static_cast<long>(edges.size()) - static_cast<long>(hexes_on_quad.size()) +
                       static_cast<long>(hexes_.size());
    if (euler != (boundary ? 1 : 2))
      return "its hexes would not form a ball around it (Euler characteristic of its link " +
             std::to_string(euler) + ")";
    for (std::uint64_t e : edges)
      if (const std::string fan = fan_problem(e, hexes_on_quad); !fan.empty()) return fan;
    for (std::size_t i = 0; i < hexes_.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (!meet_in_one_cell(hexes_[i], hexes_[j]))
          return "hexes " + std::to_string(hexes_[i].old.index()) + " and " + std::to_string(hexes_[j].old.index()) +
                 " would meet in more than one cell";
    return "";
  }

 private:
  struct Side {
    std::uint64_t id;
    std::array<VertexHandle, 2> ends;
  };
  struct Face {
    std::uint64_t id;
    std::array<VertexHandle, 4> vertices;
    std::array<Side, 4> sides;
  };
  struct Hex {
    HexHandle old;
    std::array<VertexHandle, 8> corners;
    std::array<Face, 6> faces;
  };
  static constexpr std::uint64_t merged_class = std::uint64_t{1} << 40;

  template <std::size_t N>
  static bool contains(const std::array<VertexHandle, N>& list, VertexHandle v) {
    return std::find(list.begin(), list.end(), v) != list.end();
  }

  Side side_after(EdgeHandle e) const {
    if (const auto in = plan_.edge_class_of.find(e.index()); in != plan_.edge_class_of.end())
      return {merged_class + in->second, plan_.edge_classes[in->second].vertices};
    return {e.index(), t_.edge_vertices(e)};
  }

  Face face_after(QuadHandle q) const {
    const auto in = plan_.quad_class_of.find(q.index());
    const QuadHandle shape = in == plan_.quad_class_of.end() ? q : plan_.quad_classes[in->second].members.front();
    Face f{in == plan_.quad_class_of.end() ? q.index() : merged_class + in->second,
           in == plan_.quad_class_of.end() ? t_.quad_vertices(q) : plan_.quad_classes[in->second].vertices, {}};
    for (int i = 0; i < 4; ++i) f.sides[i] = side_after(t_.quad_edges(shape)[i]);
    return f;
  }

  void add_hex(HexHandle h) {
    Hex hex{h, {}, {}};
    for (int c = 0; c < 8; ++c) hex.corners[c] = plan_.merged(t_.hex_vertices(h)[c]);
    for (int f = 0; f < 6; ++f) hex.faces[f] = face_after(t_.hex_quads(h)[f]);
    hexes_.push_back(hex);
  }

  // The hexes at v around edge e (by its id) must be one fan or one cycle, linked through faces at e.
  std::string fan_problem(std::uint64_t e, const std::map<std::uint64_t, std::vector<std::size_t>>& hexes_on_quad) const {
    std::map<std::size_t, std::size_t> parent;
    const auto root = [&](std::size_t i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    std::size_t quads = 0;
    for (std::size_t i = 0; i < hexes_.size(); ++i)
      for (const Face& f : hexes_[i].faces)
        for (const Side& side : f.sides)
          if (side.id == e) parent.try_emplace(i, i);
    for (const auto& [quad, on] : hexes_on_quad) {
      const std::uint64_t id = quad;  // (clang 14 cannot capture a structured binding)
      const Face& f = *std::find_if(hexes_[on[0]].faces.begin(), hexes_[on[0]].faces.end(),
                                    [&](const Face& g) { return g.id == id; });
      if (std::none_of(f.sides.begin(), f.sides.end(), [&](const Side& side) { return side.id == e; })) continue;
      ++quads;
      if (on.size() == 2) parent[root(on[0])] = root(on[1]);
    }
    const std::size_t hexes = parent.size();
    std::set<std::size_t> pieces;
    for (auto& [i, p] : parent) pieces.insert(root(i));
    if (pieces.size() != 1 || (quads != hexes && quads != hexes + 1))
      return "the hexes around one of its edges would not form one fan or cycle";
    return "";
  }

  static bool meet_in_one_cell(const Hex& a, const Hex& b) {
    std::vector<VertexHandle> shared;
    for (VertexHandle v : a.corners)
      if (contains(b.corners, v)) shared.push_back(v);
    if (shared.size() <= 1) return true;
    if (shared.size() == 2)
      for (const Face& f : a.faces)
        for (const Side& side : f.sides)
          if ((side.ends[0] == shared[0] && side.ends[1] == shared[1]) ||
              (side.ends[0] == shared[1] && side.ends[1] == shared[0]))
            for (const Face& g : b.faces)
              for (const Side& other : g.sides)
                if (other.id == side.id) return true;
    if (shared.size() == 4)
      for (const Face& f : a.faces)
        for (const Face& g : b.faces)
          if (f.id == g.id) return true;
    return false;
  }

  const HexTopology& t_;
  const ExtractionPlan& plan_;
  VertexHandle v_;
  std::vector<Hex> hexes_;
};

ExtractionPlan extraction_plan(const HexMesh& mesh, EdgeHandle edge) {
  const HexTopology& t = mesh.topology();
  if (!t.is_alive(edge)) throw OperationError(op_name, "edge-exists", entity_name("edge", edge) + " does not exist");
  ExtractionPlan plan;
  find_sheet(t, edge, plan);
  merge_vertices(mesh, plan);
  merge_edges(t, plan);
  merge_quads(t, plan);
  check_merges(t, plan);
  for (QuadHandle side : plan.side_quads)
    if (const QuadHandle beside = quad_beside_with_its_label(mesh, plan, side); beside.is_valid())
      plan.side_label_kept_by.emplace_back(side, beside);
  std::unordered_set<std::uint32_t> seen;
  for (const auto& c : plan.quad_classes)
    for (QuadHandle q : c.members)
      for (HexHandle h : t.quad_hexes(q))
        if (h.is_valid() && !plan.is_sheet_hex.contains(h.index()) && seen.insert(h.index()).second) {
          const auto corners = t.hex_vertices(h);
          std::array<VertexHandle, 8> list;
          std::copy(corners.begin(), corners.end(), list.begin());
          const auto merged = merged_vertices<8>(plan, list, "hex", h.index());
          const auto quads = t.hex_quads(h);
          const bool changes = merged != list || std::any_of(quads.begin(), quads.end(), [&](QuadHandle f) {
            const auto in = plan.quad_class_of.find(f.index());
            return in != plan.quad_class_of.end() && plan.quad_classes[in->second].kept != f;
          });
          if (changes) plan.rebuilt.push_back(h);  // a hex on a kept cap, with all its corners, stays
        }
  for (const ExtractionPlan::Survivor& survivor : plan.survivors)
    if (const std::string problem = MergedStar(t, plan, survivor).problem(); !problem.empty())
      throw OperationError(op_name, "result-manifold",
                           "at the vertex the sheet's edges through " + entity_name("vertex", survivor.vertex) +
                               " merge into, " + problem);
  return plan;
}

TopologyChange carry_out(HexMesh& mesh, ExtractionPlan& plan) {
  const HexTopology& t = mesh.topology();
  TopologyChange change;
  for (const auto& survivor : plan.survivors) {
    mesh.set_position(survivor.vertex, survivor.position);
    if (mesh.vertex_label(survivor.vertex) != survivor.label) mesh.set_vertex_label(survivor.vertex, survivor.label);
  }
  for (auto& c : plan.edge_classes)
    if (!c.kept.is_valid()) {
      c.made = mesh.add_edge(c.vertices[0], c.vertices[1]);
      change.created_edges.push_back(c.made);
    }
  const auto edge_now = [&](EdgeHandle e) {
    const auto in = plan.edge_class_of.find(e.index());
    return in == plan.edge_class_of.end() ? e : plan.edge_classes[in->second].result();
  };
  for (auto& c : plan.quad_classes) {
    if (c.kept.is_valid()) continue;
    const QuadHandle first = c.members.front();
    std::array<EdgeHandle, 4> sides;
    for (int i = 0; i < 4; ++i) sides[i] = edge_now(t.quad_edges(first)[i]);
    int label = 0;
    for (QuadHandle q : c.members)  // a boundary condition first, then an internal surface's label
      if (t.is_boundary(q)) label = label != 0 ? label : mesh.quad_label(q);
    for (QuadHandle q : c.members) label = label != 0 ? label : mesh.quad_label(q);
    c.made = mesh.add_quad(c.vertices, sides, label);
    change.created_quads.push_back(c.made);
  }
  const auto quad_now = [&](QuadHandle q) {
    const auto in = plan.quad_class_of.find(q.index());
    return in == plan.quad_class_of.end() ? q : plan.quad_classes[in->second].result();
  };
  struct Successor {
    std::array<VertexHandle, 8> corners;
    std::array<QuadHandle, 6> quads;
    int label;
  };
  std::vector<Successor> successors;
  for (HexHandle h : plan.rebuilt) {
    Successor s{{}, {}, mesh.hex_label(h)};
    for (int c = 0; c < 8; ++c) s.corners[c] = plan.merged(t.hex_vertices(h)[c]);
    for (int f = 0; f < 6; ++f) s.quads[f] = quad_now(t.hex_quads(h)[f]);
    successors.push_back(s);
  }
  for (HexHandle h : plan.sheet_hexes) mesh.delete_hex(h);
  for (HexHandle h : plan.rebuilt) mesh.delete_hex(h);
  change.deleted_hexes = plan.sheet_hexes;
  change.deleted_hexes.insert(change.deleted_hexes.end(), plan.rebuilt.begin(), plan.rebuilt.end());
  for (std::size_t i = 0; i < plan.rebuilt.size(); ++i) {
    const HexHandle now = mesh.add_hex(successors[i].corners, successors[i].quads, successors[i].label);
    change.created_hexes.push_back(now);
    change.replaced_hexes.emplace_back(plan.rebuilt[i], now);
  }
  for (const auto& [side, beside] : plan.side_label_kept_by) mesh.record_quad_successor(side, quad_now(beside));
  for (QuadHandle q : plan.side_quads) {
    mesh.delete_quad(q);
    change.deleted_quads.push_back(q);
  }
  for (const auto& c : plan.quad_classes)
    for (QuadHandle q : c.members)
      if (q != c.kept) {
        mesh.record_quad_successor(q, c.result());
        change.replaced_quads.emplace_back(q, c.result());
        mesh.delete_quad(q);
        change.deleted_quads.push_back(q);
      }
  for (EdgeHandle e : plan.sheet_edges) {
    mesh.delete_edge(e);
    change.deleted_edges.push_back(e);
  }
  for (const auto& c : plan.edge_classes)
    for (EdgeHandle e : c.members)
      if (e != c.kept) {
        mesh.delete_edge(e);
        change.deleted_edges.push_back(e);
      }
  for (VertexHandle v : plan.removed) {
    mesh.delete_vertex(v);
    change.deleted_vertices.push_back(v);
  }
  return change;
}

}  // namespace

void check_extract_sheet(const HexMesh& mesh, EdgeHandle edge) { (void)extraction_plan(mesh, edge); }

TopologyChange extract_sheet(HexMesh& mesh, EdgeHandle edge) {
  return all_or_nothing(mesh, [&] {
    ExtractionPlan plan = extraction_plan(mesh, edge);
    return carry_out(mesh, plan);
  });
}

}  // namespace hexdual
