#include "hexdual/flip/recipe_state.h"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include "hexdual/generate/bern_flip.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/ops/operation_error.h"

namespace hexdual {

namespace {

template <std::size_t N>
std::array<VertexHandle, N> sorted(std::array<VertexHandle, N> v) {
  std::sort(v.begin(), v.end());
  return v;
}

std::array<VertexHandle, 8> hex_vertex_array(const HexTopology& t, HexHandle h) {
  std::array<VertexHandle, 8> v;
  std::copy(t.hex_vertices(h).begin(), t.hex_vertices(h).end(), v.begin());
  return v;
}

// The live quads (hexes) on exactly these vertices.
std::vector<std::uint32_t> entities_on(const HexTopology& t, const RecipeEntity& entity,
                                       const std::vector<VertexHandle>& vertices) {
  std::vector<std::uint32_t> found;
  if (entity.kind == RecipeEntity::Kind::quad) {
    std::array<VertexHandle, 4> want;
    std::copy(vertices.begin(), vertices.end(), want.begin());
    want = sorted(want);
    for (QuadHandle q : t.quads()) {
      if (sorted(t.quad_vertices(q)) != want) continue;
      if (entity.where == RecipeEntity::Where::boundary && !t.is_boundary(q)) continue;
      if (entity.where == RecipeEntity::Where::interior && t.num_quad_hexes(q) != 2) continue;
      found.push_back(q.index());
    }
  } else {
    std::array<VertexHandle, 8> want;
    std::copy(vertices.begin(), vertices.end(), want.begin());
    want = sorted(want);
    for (HexHandle h : t.hexes())
      if (sorted(hex_vertex_array(t, h)) == want) found.push_back(h.index());
  }
  return found;
}

OperationCall call_with_ids(const RecipeStep& step, const std::vector<std::uint32_t>& ids) {
  OperationCall call;
  call.name = step.operation;
  call.kept_count = step.kept_count;
  call.line = step.line;
  call.text = format_recipe_step(step);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    EntitySelector s;
    s.kind = step.entities[i].kind == RecipeEntity::Kind::quad ? EntityKind::quad : EntityKind::hex;
    s.id = ids[i];
    s.text = (s.kind == EntityKind::quad ? "quad:" : "hex:") + std::to_string(ids[i]);
    call.arguments.push_back(std::move(s));
  }
  return call;
}

// Whether the operation is legal there: tried on a copy (recipe meshes have a few dozen hexes).
bool is_legal(const HexMesh& mesh, const OperationCall& call, std::optional<OperationError>& failure) {
  HexMesh copy = mesh;
  try {
    (void)apply_operation(copy, call);
    return true;
  } catch (const OperationError& error) {
    if (!failure) failure = error;
    return false;
  }
}

// Whether two calls give isomorphic results with the boundary fixed (boundary vertices never move here).
bool same_result(const HexMesh& mesh, const OperationCall& a, const OperationCall& b) {
  HexMesh first = mesh, second = mesh;
  (void)apply_operation(first, a);
  (void)apply_operation(second, b);
  return find_isomorphism_fixing_boundary(first, second, 1e-9).has_value();
}


// The vertices of the patch's quads that are not on its rim (an edge of exactly one patch quad).
std::vector<VertexHandle> inside_vertices(const HexTopology& t, const std::vector<QuadHandle>& quads) {
  std::map<EdgeHandle, int> uses;
  std::set<VertexHandle> all;
  for (QuadHandle q : quads) {
    for (EdgeHandle e : t.quad_edges(q)) ++uses[e];
    for (VertexHandle v : t.quad_vertices(q)) all.insert(v);
  }
  std::set<VertexHandle> rim;
  for (const auto& [e, n] : uses)
    if (n == 1)
      for (VertexHandle v : t.edge_vertices(e)) rim.insert(v);
  std::vector<VertexHandle> inside;
  for (VertexHandle v : all)
    if (!rim.contains(v)) inside.push_back(v);
  return inside;
}

std::set<VertexHandle> neighbours(const HexTopology& t, VertexHandle v) {
  std::set<VertexHandle> result;
  for (EdgeHandle e : t.edges_at_vertex(v)) {
    const auto ends = t.edge_vertices(e);
    result.insert(ends[0] == v ? ends[1] : ends[0]);
  }
  return result;
}

}  // namespace

RecipeState::RecipeState(std::string_view side) : side_(side), mesh_(make_bern_flip_side(side)) {
  for (VertexHandle v : mesh_.topology().vertices()) {
    if (names_.size() <= v.index()) names_.resize(v.index() + 1);
    names_[v.index()] = "v" + std::to_string(v.index() + 1);
  }
}

VertexHandle RecipeState::vertex(std::string_view name) const {
  for (std::uint32_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name && mesh_.topology().is_alive(VertexHandle(i))) return VertexHandle(i);
  throw std::invalid_argument("no vertex is named '" + std::string(name) + "' here");
}

OperationCall RecipeState::resolve(const RecipeStep& step) const {
  std::vector<std::vector<std::uint32_t>> candidates;
  for (const RecipeEntity& entity : step.entities) {
    std::vector<VertexHandle> vertices;
    try {
      for (const std::string& name : entity.vertices) vertices.push_back(vertex(name));
    } catch (const std::invalid_argument& error) {
      throw OperationError(step.operation, "entity-exists", format_recipe_step(step) + ": " + error.what());
    }
    candidates.push_back(entities_on(mesh_.topology(), entity, vertices));
    if (candidates.back().empty())
      throw OperationError(step.operation, "entity-exists",
                           format_recipe_step(step) + ": no such entity on those vertices");
  }
  // Every combination of candidates on which the operation is legal.
  std::vector<std::vector<std::uint32_t>> legal;
  std::optional<OperationError> failure;
  std::vector<std::size_t> at(candidates.size(), 0);
  while (true) {
    std::vector<std::uint32_t> ids;
    for (std::size_t i = 0; i < candidates.size(); ++i) ids.push_back(candidates[i][at[i]]);
    std::set<std::uint32_t> distinct(ids.begin(), ids.end());
    if (distinct.size() == ids.size() && is_legal(mesh_, call_with_ids(step, ids), failure)) legal.push_back(ids);
    std::size_t i = 0;
    while (i < candidates.size() && ++at[i] == candidates[i].size()) at[i++] = 0;
    if (i == candidates.size()) break;
  }
  if (legal.empty()) {
    if (failure) throw *failure;
    throw OperationError(step.operation, "entity-exists", format_recipe_step(step) + ": an entity is named twice");
  }
  // Several legal places that give the same result (up to an isomorphism fixing the boundary, such as the
  // two hexes of one pillow for ap-inverse) are one place: take the first.
  if (legal.size() > 1) {
    const bool one_result = std::all_of(legal.begin() + 1, legal.end(), [&](const auto& ids) {
      return same_result(mesh_, call_with_ids(step, legal.front()), call_with_ids(step, ids));
    });
    if (one_result) legal.resize(1);
  }
  if (legal.size() > 1)
    throw OperationError(step.operation, "unambiguous-selection",
                         format_recipe_step(step) + " fits " + std::to_string(legal.size()) + " legal places");
  return call_with_ids(step, legal.front());
}

TopologyChange RecipeState::apply(const RecipeStep& step) {
  const OperationCall call = resolve(step);
  const HexTopology& t = mesh_.topology();
  std::vector<VertexHandle> split_before;
  if (step.operation.starts_with("oc")) {
    std::vector<QuadHandle> patch;
    for (const EntitySelector& s : call.arguments) patch.push_back(QuadHandle(*s.id));
    split_before = inside_vertices(t, patch);
  }
  const TopologyChange change = apply_operation(mesh_, call);
  for (VertexHandle v : change.deleted_vertices) names_[v.index()].clear();
  name_new_vertices(step, change, split_before);
  return change;
}

void RecipeState::name_new_vertices(const RecipeStep& step, const TopologyChange& change,
                                    const std::vector<VertexHandle>& split_before) {
  const HexTopology& t = mesh_.topology();
  std::vector<VertexHandle> written;
  for (const RecipeEntity& entity : step.entities)
    for (const std::string& name : entity.vertices)
      for (std::uint32_t i = 0; i < names_.size(); ++i)
        if (names_[i] == name && std::find(written.begin(), written.end(), VertexHandle(i)) == written.end())
          written.push_back(VertexHandle(i));
  const std::set<VertexHandle> created(change.created_vertices.begin(), change.created_vertices.end());
  std::map<VertexHandle, VertexHandle> origin;  // created vertex -> the written vertex it comes from
  if (step.operation == "ap" || step.operation == "fs") {
    for (VertexHandle c : change.created_vertices) {
      std::set<VertexHandle> old;
      for (VertexHandle n : neighbours(t, c))
        if (!created.contains(n)) old.insert(n);
      for (VertexHandle w : written) {
        const std::set<VertexHandle> around = neighbours(t, w);
        // AP: a' is joined to a. FS: a* is joined to H's and K's corners next to a, which a is joined to.
        const bool match = step.operation == "ap"
                               ? old.size() == 1 && *old.begin() == w
                               : !old.empty() && std::all_of(old.begin(), old.end(), [&](VertexHandle n) {
                                   return around.contains(n);
                                 });
        if (match) {
          if (origin.contains(c)) throw std::logic_error("recipe naming: two origins for a new vertex");
          origin[c] = w;
        }
      }
    }
  } else if (!change.created_vertices.empty()) {
    std::vector<VertexHandle> split;
    for (VertexHandle v : split_before)
      if (t.is_alive(v)) split.push_back(v);
    if (split.size() != change.created_vertices.size())
      throw std::logic_error("recipe naming: the open-collapse made " + std::to_string(change.created_vertices.size()) +
                             " vertices for " + std::to_string(split.size()) + " split vertices");
    for (std::size_t i = 0; i < split.size(); ++i) origin[change.created_vertices[i]] = split[i];
  }
  if (origin.size() != change.created_vertices.size())
    throw std::logic_error("recipe naming: a new vertex of '" + format_recipe_step(step) + "' has no origin");
  for (VertexHandle w : written)
    for (const auto& [c, o] : origin)
      if (o == w) {
        if (names_.size() <= c.index()) names_.resize(c.index() + 1);
        names_[c.index()] = "n" + std::to_string(next_new_name_++);
      }
}

RecipeStep RecipeState::describe(const OperationCall& call) const {
  static constexpr std::string_view dual_operations[] = {"ap", "ap-inverse", "fs", "fs-inverse", "oc", "oc-inverse", "oc-patch"};
  if (std::find(std::begin(dual_operations), std::end(dual_operations), call.name) == std::end(dual_operations))
    throw OperationError("describe", "dual-operation",
                         "'" + call.text + "': recipes hold the dual operations only (ap, ap-inverse, fs, fs-inverse, "
                         "oc, oc-inverse, oc-patch)");
  const HexTopology& t = mesh_.topology();
  RecipeStep step;
  step.operation = call.name;
  step.kept_count = call.kept_count;
  for (const EntitySelector& s : call.arguments) {
    if (!s.id) throw OperationError("describe", "ids", "'" + s.text + "' is not given by id");
    RecipeEntity entity;
    if (s.kind == EntityKind::quad) {
      const QuadHandle q(*s.id);
      if (!t.is_alive(q)) throw OperationError("describe", "entity-exists", "'" + s.text + "' does not exist");
      for (VertexHandle v : t.quad_vertices(q)) entity.vertices.push_back(name(v));
      const auto cycle = t.quad_vertices(q);
      const std::vector<VertexHandle> vs(cycle.begin(), cycle.end());
      if (entities_on(t, entity, vs).size() > 1)
        entity.where = t.is_boundary(q) ? RecipeEntity::Where::boundary : RecipeEntity::Where::interior;
    } else if (s.kind == EntityKind::hex) {
      const HexHandle h(*s.id);
      if (!t.is_alive(h)) throw OperationError("describe", "entity-exists", "'" + s.text + "' does not exist");
      entity.kind = RecipeEntity::Kind::hex;
      for (VertexHandle v : t.hex_vertices(h)) entity.vertices.push_back(name(v));
    } else {
      throw OperationError("describe", "kind", "'" + s.text + "': recipes name quads and hexes only");
    }
    step.entities.push_back(std::move(entity));
  }
  OperationCall back;
  try {
    back = resolve(step);
  } catch (const OperationError& error) {
    throw OperationError("describe", "unambiguous-name",
                         "'" + format_recipe_step(step) + "' does not name '" + call.text + "': " + error.what());
  }
  bool same = true;
  for (std::size_t i = 0; i < back.arguments.size(); ++i) same &= *back.arguments[i].id == *call.arguments[i].id;
  if (!same && !same_result(mesh_, back, call))
    throw OperationError("describe", "unambiguous-name",
                         "'" + format_recipe_step(step) + "' names another place than '" + call.text + "'");
  return step;
}

}  // namespace hexdual
