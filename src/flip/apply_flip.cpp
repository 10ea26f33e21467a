#include "hexdual/flip/apply_flip.h"

#include <Eigen/Dense>
#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "hexdual/flip/recipe_state.h"
#include "hexdual/generate/bern_flip.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/ops/all_or_nothing.h"
#include "hexdual/ops/open_collapse.h"
#include "hexdual/ops/operation_call.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/topology/isomorphism.h"

namespace hexdual {

namespace {

[[noreturn]] void refuse(const std::string& precondition, const std::string& message) {
  throw OperationError("flip", precondition, message);
}

// An affine map fitted by least squares to send points `from` onto `to`, with what is left over at each.
struct BoundaryFit {
  Eigen::Matrix<double, 4, 3> map;
  std::vector<Eigen::Vector3d> residuals;  // to[i] - apply(from[i])
  double squared_residual = 0.0;
  [[nodiscard]] Eigen::Vector3d apply(const Eigen::Vector3d& p) const {
    return (Eigen::RowVector4d(p.x(), p.y(), p.z(), 1.0) * map).transpose();
  }
};

BoundaryFit fit_boundary(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to) {
  Eigen::MatrixXd a(from.size(), 4), b(from.size(), 3);
  for (std::size_t i = 0; i < from.size(); ++i) {
    a.row(static_cast<Eigen::Index>(i)) << from[i].x(), from[i].y(), from[i].z(), 1.0;
    b.row(static_cast<Eigen::Index>(i)) = to[i].transpose();
  }
  BoundaryFit fit;
  fit.map = a.colPivHouseholderQr().solve(b);
  for (std::size_t i = 0; i < from.size(); ++i) {
    fit.residuals.push_back(to[i] - fit.apply(from[i]));
    fit.squared_residual += fit.residuals.back().squaredNorm();
  }
  return fit;
}

// The squared diagonal of the points' bounding box.
double squared_extent(const std::vector<Eigen::Vector3d>& points) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : points) box.extend(p);
  return box.isEmpty() ? 0.0 : box.diagonal().squaredNorm();
}

// Whether `a` fits better than `b`: a smaller residual, or, where the boundary is symmetric and both fit
// equally well, a map nearer a pure scaling (the larger trace of its linear part), so that a symmetric place
// gets the canonical side's orientation whatever its numbering.
bool better_fit(const BoundaryFit& a, const BoundaryFit& b, double tolerance) {
  if (a.squared_residual < b.squared_residual - tolerance) return true;
  if (a.squared_residual > b.squared_residual + tolerance) return false;
  const double ta = a.map.topRows<3>().trace(), tb = b.map.topRows<3>().trace();
  return ta > tb + 1e-9 * std::max(std::abs(ta), std::abs(tb));
}

// The place's hexes as a mesh of their own, with the maps back to the mesh they come from.
struct Region {
  HexMesh mesh;
  std::vector<VertexHandle> vertex_origin;
  std::vector<QuadHandle> quad_origin;
  std::vector<HexHandle> hex_origin;
  std::unordered_map<VertexHandle, VertexHandle> vertex_of;  // mesh vertex -> region vertex
};

Region extract_region(const HexMesh& mesh, const std::vector<HexHandle>& hexes) {
  const HexTopology& t = mesh.topology();
  Region r;
  std::unordered_map<EdgeHandle, EdgeHandle> edge_of;
  std::unordered_map<QuadHandle, QuadHandle> quad_of;
  auto vertex = [&](VertexHandle v) {
    auto [it, fresh] = r.vertex_of.try_emplace(v);
    if (fresh) {
      it->second = r.mesh.add_vertex(mesh.position(v));
      r.vertex_origin.push_back(v);
    }
    return it->second;
  };
  auto edge = [&](EdgeHandle e) {
    auto [it, fresh] = edge_of.try_emplace(e);
    if (fresh) it->second = r.mesh.add_edge(vertex(t.edge_vertices(e)[0]), vertex(t.edge_vertices(e)[1]));
    return it->second;
  };
  auto quad = [&](QuadHandle q) {
    auto [it, fresh] = quad_of.try_emplace(q);
    if (fresh) {
      std::array<VertexHandle, 4> v;
      std::array<EdgeHandle, 4> e;
      for (int i = 0; i < 4; ++i) {
        v[i] = vertex(t.quad_vertices(q)[i]);
        e[i] = edge(t.quad_edges(q)[i]);
      }
      it->second = r.mesh.add_quad(v, e);
      r.quad_origin.push_back(q);
    }
    return it->second;
  };
  for (HexHandle h : hexes) {
    std::array<VertexHandle, 8> v;
    std::array<QuadHandle, 6> q;
    for (int i = 0; i < 8; ++i) v[i] = vertex(t.hex_vertices(h)[i]);
    for (int f = 0; f < 6; ++f) q[f] = quad(t.hex_quads(h)[f]);
    r.mesh.add_hex(v, q);
    r.hex_origin.push_back(h);
  }
  return r;
}

// The vertices on the boundary quads of a mesh.
std::vector<VertexHandle> boundary_vertices(const HexTopology& t) {
  std::set<VertexHandle> on;
  for (QuadHandle q : t.quads())
    if (t.is_boundary(q))
      for (VertexHandle v : t.quad_vertices(q)) on.insert(v);
  return {on.begin(), on.end()};
}

// The lockstep run of one recipe.
class FlipRun {
 public:
  FlipRun(HexMesh& mesh, const FlipPlace& place, const FlipRecipe& recipe)
      : mesh_(mesh), place_(place), recipe_(recipe), canonical_(place.side) {
    region_.assign(place.hexes.begin(), place.hexes.end());
    for (VertexHandle v : boundary_vertices(canonical_.mesh().topology())) {
      rim_.emplace_back(v, place.vertices[v.index()]);
      rim_positions_[place.vertices[v.index()]] = mesh.position(place.vertices[v.index()]);
    }
  }

  FlipResult run() {
    for (const RecipeStep& step : recipe_.steps) run_step(step);
    check_result();
    place_inside_vertices();
    FlipResult result;
    result.change = net_change();
    result.hexes = region_;
    result.steps = steps_;
    return result;
  }

 private:
  void run_step(const RecipeStep& step) {
    const auto index = static_cast<std::size_t>(&step - recipe_.steps.data()) + 1;
    const std::string where =
        "step " + std::to_string(index) + " (line " + std::to_string(step.line) + ") '" + format_recipe_step(step) + "'";
    OperationCall call;
    try {
      call = canonical_.resolve(step);
    } catch (const OperationError& error) {
      refuse("recipe-step", where + " does not apply to side " + place_.side + ": " + error.what());
    }
    const Region region = extract_region(mesh_, region_);
    IsomorphismOptions options;
    for (const auto& [c, m] : rim_) {
      const auto in_region = region.vertex_of.find(m);
      if (in_region == region.vertex_of.end())
        refuse("in-lockstep", where + ": vertex " + std::to_string(m.index()) + " of the place's boundary is gone");
      options.fixed_vertices.emplace_back(c, in_region->second);
    }
    const auto map = find_isomorphism(canonical_.mesh().topology(), region.mesh.topology(), options);
    if (!map) refuse("in-lockstep", where + ": the place no longer matches the recipe's side (a bug)");
    OperationCall in_mesh = call;
    for (EntitySelector& s : in_mesh.arguments) {
      s.id = s.kind == EntityKind::quad ? region.quad_origin[(*map)(QuadHandle(*s.id)).index()].index()
                                        : region.hex_origin[(*map)(HexHandle(*s.id)).index()].index();
      s.text = (s.kind == EntityKind::quad ? "quad:" : "hex:") + std::to_string(*s.id);
    }
    keep_rim_vertices(in_mesh);
    in_mesh.text = call.name;
    for (std::size_t i = 0; i < in_mesh.arguments.size(); ++i)
      in_mesh.text += (call.name == "oc-patch" && i == in_mesh.kept_count ? " / " : " ") + in_mesh.arguments[i].text;
    steps_.push_back(in_mesh.text);
    const std::set<HexHandle> inside(region_.begin(), region_.end());
    const auto outside_before = hexes_next_to(in_mesh, inside);
    TopologyChange change;
    try {
      change = run_in_mesh(in_mesh, inside);
    } catch (const OperationError& error) {
      refuse("recipe-step", where + " failed in the mesh as '" + in_mesh.text + "': " + error.what());
    }
    std::vector<Vec3> rim_before;
    for (const auto& [c, m] : rim_) rim_before.push_back(canonical_.mesh().position(c));
    (void)canonical_.apply(step);
    follow_merged_rim(rim_before, where);
    track(change, inside, outside_before);
  }

  // An open-collapse deletes the vertices of its merged group that the kept group lacks (each merges into
  // its image). When those include vertices of the place's rim, the mesh runs the other direction, which
  // gives the same result up to isomorphism (the merge identifies each pair either way), so that the rim
  // and everything outside keep their handles.
  void keep_rim_vertices(OperationCall& call) const {
    if (!call.name.starts_with("oc")) return;
    const std::size_t kept = call.name == "oc-patch" ? call.kept_count : 1;
    const HexTopology& t = mesh_.topology();
    const auto vertices_of = [&](std::size_t from, std::size_t to) {
      std::set<VertexHandle> vertices;
      for (std::size_t i = from; i < to; ++i)
        for (VertexHandle v : t.quad_vertices(QuadHandle(*call.arguments[i].id))) vertices.insert(v);
      return vertices;
    };
    const std::set<VertexHandle> kept_vertices = vertices_of(0, kept);
    const std::set<VertexHandle> merged_vertices = vertices_of(kept, call.arguments.size());
    const auto loses_rim = [&](const std::set<VertexHandle>& deleted, const std::set<VertexHandle>& kept_side) {
      return std::any_of(deleted.begin(), deleted.end(),
                         [&](VertexHandle v) { return !kept_side.contains(v) && rim_positions_.contains(v); });
    };
    if (!loses_rim(merged_vertices, kept_vertices) || loses_rim(kept_vertices, merged_vertices)) return;
    std::rotate(call.arguments.begin(), call.arguments.begin() + static_cast<std::ptrdiff_t>(kept),
                call.arguments.end());
    if (call.name == "oc-patch") call.kept_count = call.arguments.size() - kept;
  }

  // A rim vertex that the step merged away on the canonical side lives on in its partner, which the merge
  // leaves where the rim vertex was (a merged pair stays at its boundary vertex).
  void follow_merged_rim(const std::vector<Vec3>& before, const std::string& where) {
    const HexMesh& canonical = canonical_.mesh();
    for (std::size_t i = 0; i < rim_.size(); ++i) {
      if (canonical.topology().is_alive(rim_[i].first)) continue;
      const auto vertices = canonical.topology().vertices();
      const auto partner = std::find_if(vertices.begin(), vertices.end(),
                                        [&](VertexHandle v) { return canonical.position(v) == before[i]; });
      if (partner == vertices.end())
        refuse("in-lockstep", where + " merged away vertex " + canonical_.side() + " boundary vertex " +
                                  std::to_string(rim_[i].first.index() + 1) + " of the recipe's side (a bug)");
      rim_[i].first = *partner;
    }
  }

  // The hexes outside the place at the vertices of the call's quads, with their corners.
  [[nodiscard]] std::map<HexHandle, std::array<VertexHandle, 8>> hexes_next_to(const OperationCall& call,
                                                                               const std::set<HexHandle>& inside) const {
    const HexTopology& t = mesh_.topology();
    std::map<HexHandle, std::array<VertexHandle, 8>> outside;
    for (const EntitySelector& s : call.arguments) {
      std::vector<VertexHandle> corners;
      if (s.kind == EntityKind::quad) {
        for (VertexHandle v : t.quad_vertices(QuadHandle(*s.id))) corners.push_back(v);
      } else {
        for (VertexHandle v : t.hex_vertices(HexHandle(*s.id))) corners.push_back(v);
      }
      for (VertexHandle v : corners)
        for (HexHandle h : t.hexes_at_vertex(v))
          if (!inside.contains(h)) std::copy(t.hex_vertices(h).begin(), t.hex_vertices(h).end(), outside[h].begin());
    }
    return outside;
  }

  TopologyChange run_in_mesh(const OperationCall& call, const std::set<HexHandle>& inside) {
    if (!call.name.starts_with("oc")) return apply_operation(mesh_, call);
    const HexTopology& t = mesh_.topology();
    OpenCollapsePatch patch;
    if (call.name == "oc-patch") {
      for (std::size_t i = 0; i < call.arguments.size(); ++i)
        (i < call.kept_count ? patch.kept : patch.merged).push_back(QuadHandle(*call.arguments[i].id));
    } else {
      patch = open_collapse_two_quad_patch(mesh_, QuadHandle(*call.arguments[0].id), QuadHandle(*call.arguments[1].id));
    }
    // The side outside the place keeps the original entities, so that nothing outside changes handle.
    for (const auto* group : {&patch.kept, &patch.merged})
      for (QuadHandle q : *group)
        for (HexHandle h : t.quad_hexes(q))
          if (h.is_valid() && !inside.contains(h) && !patch.keep_side.is_valid()) patch.keep_side = h;
    if (!patch.keep_side.is_valid()) patch.keep_side = outside_hex_at_split_entities(patch, inside);
    return open_collapse_patch(mesh_, patch);
  }

  // A hex outside the place at an entity the open-collapse splits (an edge of two patch quads, or a vertex
  // on no rim edge of the patch): such a hex touches the patch only there, not through a patch quad, and
  // must be on the side that keeps the originals too. Invalid when there is none.
  [[nodiscard]] HexHandle outside_hex_at_split_entities(const OpenCollapsePatch& patch,
                                                        const std::set<HexHandle>& inside) const {
    const HexTopology& t = mesh_.topology();
    std::map<EdgeHandle, int> quads_at;  // how many patch quads have each edge
    for (const auto* group : {&patch.kept, &patch.merged})
      for (QuadHandle q : *group)
        for (EdgeHandle e : t.quad_edges(q)) ++quads_at[e];
    std::set<VertexHandle> on_rim, split_vertices;
    for (const auto& [e, count] : quads_at)
      if (count == 1)
        for (VertexHandle v : t.edge_vertices(e)) on_rim.insert(v);
    for (const auto& [e, count] : quads_at)
      for (VertexHandle v : t.edge_vertices(e))
        if (!on_rim.contains(v)) split_vertices.insert(v);
    const auto outside_at = [&](VertexHandle v) {
      for (HexHandle h : t.hexes_at_vertex(v))
        if (!inside.contains(h)) return h;
      return HexHandle();
    };
    for (VertexHandle v : split_vertices)
      if (const HexHandle h = outside_at(v); h.is_valid()) return h;
    for (const auto& [e, count] : quads_at) {
      if (count < 2) continue;
      for (QuadHandle q : t.quads_at_edge(e).to_vector())
        for (HexHandle h : t.quad_hexes(q))
          if (h.is_valid() && !inside.contains(h)) return h;
    }
    return HexHandle();
  }

  // The place after a step: its hexes minus the deleted, plus the created that are not re-created
  // neighbours (an open-collapse re-creates the hexes at what it changes, outside ones included).
  void track(const TopologyChange& change, const std::set<HexHandle>& inside,
             std::map<HexHandle, std::array<VertexHandle, 8>> outside) {
    const HexTopology& t = mesh_.topology();
    std::vector<std::array<VertexHandle, 8>> recreated;
    for (HexHandle h : change.deleted_hexes)
      if (!inside.contains(h) && outside.contains(h)) recreated.push_back(outside.at(h));
    std::erase_if(region_, [&](HexHandle h) { return !t.is_alive(h); });
    for (HexHandle h : change.created_hexes) {
      std::array<VertexHandle, 8> corners;
      std::copy(t.hex_vertices(h).begin(), t.hex_vertices(h).end(), corners.begin());
      const auto match = std::find(recreated.begin(), recreated.end(), corners);
      if (match != recreated.end()) {
        recreated.erase(match);
        continue;
      }
      region_.push_back(h);
    }
    record(change);
  }

  void record(const TopologyChange& c) {
    auto merge = [](auto& created, auto& deleted, const auto& made, const auto& gone) {
      for (auto h : gone) {
        if (created.erase(h) == 0) deleted.insert(h);
      }
      created.insert(made.begin(), made.end());
    };
    merge(created_v_, deleted_v_, c.created_vertices, c.deleted_vertices);
    merge(created_e_, deleted_e_, c.created_edges, c.deleted_edges);
    merge(created_q_, deleted_q_, c.created_quads, c.deleted_quads);
    // Successors, traced back to the hexes before the flip: a hex the run made itself has no predecessor.
    for (const auto& [old, now] : c.replaced_hexes) {
      const auto traced = original_of_.find(old);
      if (traced != original_of_.end()) {
        original_of_[now] = traced->second;
        original_of_.erase(traced);
      } else if (!created_h_.contains(old)) {
        original_of_[now] = old;
      }
    }
    merge(created_h_, deleted_h_, c.created_hexes, c.deleted_hexes);
  }

  [[nodiscard]] TopologyChange net_change() const {
    TopologyChange c;
    const std::set<HexHandle> inside(region_.begin(), region_.end());
    c.created_vertices.assign(created_v_.begin(), created_v_.end());
    c.deleted_vertices.assign(deleted_v_.begin(), deleted_v_.end());
    c.created_edges.assign(created_e_.begin(), created_e_.end());
    c.deleted_edges.assign(deleted_e_.begin(), deleted_e_.end());
    c.created_quads.assign(created_q_.begin(), created_q_.end());
    c.deleted_quads.assign(deleted_q_.begin(), deleted_q_.end());
    for (HexHandle h : created_h_)
      if (inside.contains(h)) c.created_hexes.push_back(h);
    for (HexHandle h : deleted_h_)
      if (std::find(place_.hexes.begin(), place_.hexes.end(), h) != place_.hexes.end()) c.deleted_hexes.push_back(h);
    // Only neighbours keep their numbers: the place is replaced by the other side, whose hexes are new
    // elements even where a step re-created one of the place's (their faces are not the old ones).
    for (const auto& [now, original] : original_of_)
      if (mesh_.topology().is_alive(now) &&
          std::find(place_.hexes.begin(), place_.hexes.end(), original) == place_.hexes.end())
        c.replaced_hexes.emplace_back(original, now);
    return c;
  }

  // The place must now hold the other side, with its boundary where it was.
  void check_result() {
    const HexMesh other = make_bern_flip_side(bern_flip_other_side(place_.side));
    const Region region = extract_region(mesh_, region_);
    const auto pairs = pair_boundary_vertices(canonical_.mesh(), other, 1e-9);
    if (!pairs) refuse("result", "the recipe moved the boundary of side " + place_.side + " (a bug)");
    IsomorphismOptions options;
    std::map<VertexHandle, VertexHandle> mesh_of;  // canonical boundary vertex -> mesh vertex
    for (const auto& [c, m] : rim_) mesh_of[c] = m;
    for (const auto& [c, o] : *pairs) {
      const auto m = mesh_of.find(c);
      const auto in_region = m == mesh_of.end() ? region.vertex_of.end() : region.vertex_of.find(m->second);
      if (in_region == region.vertex_of.end())
        refuse("result", "a boundary vertex of side " + place_.side + " is no longer on the place's boundary (a bug)");
      options.fixed_vertices.emplace_back(o, in_region->second);
    }
    other_to_region_ = find_isomorphism(other.topology(), region.mesh.topology(), options);
    if (!other_to_region_)
      refuse("result", "the recipe for " + place_.side + " did not give side " +
                           std::string(bern_flip_other_side(place_.side)) + " with the boundary fixed");
    region_origin_ = region.vertex_origin;
    other_ = other;
  }

  // The other side's inside vertices, placed by an affine least-squares fit of its canonical boundary onto
  // the place's, plus an inverse-distance blend of the fit's residuals. The boundary-fixed isomorphism is
  // one of several that put the other side into the region: composed with each automorphism of the other
  // side, it pairs the canonical boundary with the place's in each way the side's symmetry allows. Which
  // one check_result found depends on how the place was embedded (its hex order, say); the fit takes the
  // pairing it matches best, so that a renumbered place gets the same geometry (review: the (0,0) flip put
  // the inside vertex outside under one hex order).
  void place_inside_vertices() {
    const HexTopology& o = other_.topology();
    std::vector<VertexHandle> boundary, inside;
    const std::vector<VertexHandle> on = boundary_vertices(o);
    for (VertexHandle v : o.vertices())
      (std::binary_search(on.begin(), on.end(), v) ? boundary : inside).push_back(v);
    std::vector<Eigen::Vector3d> from;
    for (VertexHandle v : boundary) from.push_back(other_.position(v));
    const auto mesh_vertex = [&](const IsomorphismMap& automorphism, VertexHandle v) {
      return region_origin_[(*other_to_region_)(automorphism(v)).index()];
    };
    const std::vector<IsomorphismMap> automorphisms = automorphisms_of(o);
    std::optional<BoundaryFit> best;
    std::size_t chosen = 0;
    double tolerance = 0.0;  // of the squared residual: fits closer than this are equally good
    for (std::size_t k = 0; k < automorphisms.size(); ++k) {
      std::vector<Eigen::Vector3d> to;
      for (VertexHandle v : boundary) to.push_back(position_before(mesh_vertex(automorphisms[k], v)));
      if (k == 0) tolerance = 1e-18 * squared_extent(to) * static_cast<double>(to.size());
      BoundaryFit fit = fit_boundary(from, to);
      if (!best || better_fit(fit, *best, tolerance)) {
        best = std::move(fit);
        chosen = k;
      }
    }
    for (VertexHandle v : inside) {
      const Eigen::Vector3d p = other_.position(v);
      Eigen::Vector3d residual = Eigen::Vector3d::Zero();
      double weights = 0.0;
      for (std::size_t i = 0; i < from.size(); ++i) {
        const double d2 = (from[i] - p).squaredNorm();
        const double w = 1.0 / std::max(d2 * d2, 1e-300);
        residual += w * best->residuals[i];
        weights += w;
      }
      Eigen::Vector3d q = best->apply(p) + residual / weights;
      if (!q.allFinite()) q = best->apply(p);
      mesh_.set_position(mesh_vertex(automorphisms[chosen], v), q);
    }
    for (const auto& [m, p] : rim_positions_) mesh_.set_position(m, p);
  }

  // Where a vertex of the place's boundary was before the recipe (a step may move it; the run puts it back).
  [[nodiscard]] Eigen::Vector3d position_before(VertexHandle v) const {
    const auto rim = rim_positions_.find(v);
    return rim != rim_positions_.end() ? rim->second : mesh_.position(v);
  }

  // The automorphisms of a connected side, the identity first: each sends hex 0 to some hex under some
  // symmetry of the cube, and in a connected cell complex that fixes it.
  static std::vector<IsomorphismMap> automorphisms_of(const HexTopology& side) {
    std::vector<IsomorphismMap> found;
    const HexHandle first = *side.hexes().begin();
    for (HexHandle image : side.hexes())
      for (const CubeSymmetry& symmetry : cube_symmetries()) {
        IsomorphismOptions options;
        for (int c = 0; c < 8; ++c)
          options.fixed_vertices.emplace_back(side.hex_vertices(first)[c], side.hex_vertices(image)[symmetry.corner[c]]);
        if (std::optional<IsomorphismMap> map = find_isomorphism(side, side, options)) found.push_back(std::move(*map));
      }
    return found;  // hex 0 onto itself under the identity symmetry comes first
  }

  HexMesh& mesh_;
  const FlipPlace& place_;
  const FlipRecipe& recipe_;
  RecipeState canonical_;
  std::vector<HexHandle> region_;
  std::vector<std::pair<VertexHandle, VertexHandle>> rim_;  // canonical boundary vertex -> mesh vertex
  std::map<VertexHandle, Vec3> rim_positions_;
  std::vector<std::string> steps_;
  std::set<VertexHandle> created_v_, deleted_v_;
  std::set<EdgeHandle> created_e_, deleted_e_;
  std::set<QuadHandle> created_q_, deleted_q_;
  std::set<HexHandle> created_h_, deleted_h_;
  std::map<HexHandle, HexHandle> original_of_;  // a hex the run re-created -> the hex it was before the flip
  std::optional<IsomorphismMap> other_to_region_;
  std::vector<VertexHandle> region_origin_;
  HexMesh other_;
};

std::string place_text(const FlipPlace& place) {
  std::string text = "the place of side " + place.side + " at hexes";
  for (HexHandle h : place.hexes) text += " " + std::to_string(h.index());
  return text;
}

// Refuses a place that is not one find_flip_places gives now (see apply_flip.h): the steps trust its
// entities and their roles.
void check_place(const HexMesh& mesh, const FlipPlace& place) {
  const HexTopology& t = mesh.topology();
  for (HexHandle h : place.hexes)
    if (!t.is_alive(h)) refuse("place-exists", "hex " + std::to_string(h.index()) + " of the place does not exist");
  for (VertexHandle v : place.vertices)
    if (!t.is_alive(v)) refuse("place-exists", "vertex " + std::to_string(v.index()) + " of the place does not exist");
  const FlipPlaces found = find_flip_places_and_refusals(mesh, place.side, place.hexes);
  const auto same = [&](const FlipPlace& other) { return other.hexes == place.hexes && other.vertices == place.vertices; };
  if (std::any_of(found.places.begin(), found.places.end(), same)) return;
  for (const RefusedFlipPlace& refused : found.refused)
    if (same(refused.place)) refuse("place-valid", place_text(place) + " may not be flipped: " + refused.reason);
  refuse("place-valid", place_text(place) + " is no place of that side in the mesh as it is (its hexes and vertices "
                        "do not play the side's there)");
}

}  // namespace

FlipResult apply_flip(HexMesh& mesh, const FlipPlace& place, const FlipRecipe& recipe) {
  if (recipe.from != place.side)
    refuse("recipe-side", "the recipe starts from side " + recipe.from + ", the place is side " + place.side);
  check_place(mesh, place);
  return all_or_nothing(mesh, [&] { return FlipRun(mesh, place, recipe).run(); });
}

FlipResult apply_flip(HexMesh& mesh, const FlipPlace& place) {
  const std::optional<FlipRecipe> recipe = builtin_flip_recipe(place.side);
  if (!recipe)
    refuse("recipe-known", "no composition of the dual operations is known for the flip from side " + place.side +
                               " (see docs/flips.md)");
  return apply_flip(mesh, place, *recipe);
}

}  // namespace hexdual
