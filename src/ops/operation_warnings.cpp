#include "hexdual/ops/operation_warnings.h"

#include <fmt/format.h>

#include <algorithm>

#include "hexdual/ops/face_shrink.h"
#include "hexdual/ops/face_shrink_obstacle.h"
#include "hexdual/ops/operation_error.h"

namespace hexdual {

namespace {

// Whether face_shrink's preconditions hold at q: the geometric warning is for an operation that will run.
bool face_shrink_allowed(const HexMesh& mesh, QuadHandle q) {
  try {
    check_face_shrink(mesh, q);
    return true;
  } catch (const OperationError&) {
    return false;
  }
}

const char* kind_name(EntityKind kind) {
  switch (kind) {
    case EntityKind::vertex: return "vertex";
    case EntityKind::edge: return "edge";
    case EntityKind::quad: return "quad";
    case EntityKind::hex: return "hex";
  }
  return "entity";
}

// The entity's centroid and the largest distance from it to one of its vertices.
template <class Handle>
std::pair<Vec3, double> centre_and_radius(const HexMesh& mesh, Handle h, const auto& vertices) {
  const Vec3 centre = mesh.centroid(h);
  double radius = 0.0;
  for (VertexHandle v : vertices) radius = std::max(radius, (mesh.position(v) - centre).norm());
  return {centre, radius};
}

std::pair<Vec3, double> centre_and_radius(const HexMesh& mesh, EntityKind kind, std::uint32_t id) {
  const HexTopology& t = mesh.topology();
  switch (kind) {
    case EntityKind::edge: return centre_and_radius(mesh, EdgeHandle(id), t.edge_vertices(EdgeHandle(id)));
    case EntityKind::quad: return centre_and_radius(mesh, QuadHandle(id), t.quad_vertices(QuadHandle(id)));
    case EntityKind::hex: return centre_and_radius(mesh, HexHandle(id), t.hex_vertices(HexHandle(id)));
    case EntityKind::vertex: break;
  }
  return {mesh.position(VertexHandle(id)), 0.0};
}

// The entities the selector names, or none when it names nothing (the operation says why).
std::vector<std::uint32_t> selected_or_none(const HexMesh& mesh, const EntitySelector& selector) {
  try {
    return select_entities(mesh, selector);
  } catch (const OperationError&) {
    return {};
  }
}

}  // namespace

std::optional<std::string> far_point_warning(const HexMesh& mesh, const EntitySelector& selector) {
  if (selector.id || selector.file_number || selector.label || selector.box || selector.kind == EntityKind::vertex)
    return std::nullopt;
  const std::vector<std::uint32_t> nearest = selected_or_none(mesh, selector);
  if (nearest.empty()) return std::nullopt;
  const auto [centre, radius] = centre_and_radius(mesh, selector.kind, nearest.front());
  const double distance = (centre - selector.point).norm();
  if (distance <= 2.0 * radius) return std::nullopt;
  const char* kind = kind_name(selector.kind);
  return fmt::format("'{}' is {:.6g} from the nearest {} ({}:{}), far outside it (its radius is {:.3g})",
                     selector.text, distance, kind, kind, nearest.front(), radius);
}

std::vector<std::string> operation_warnings(const HexMesh& mesh, const OperationCall& call) {
  std::vector<std::string> warnings;
  for (const EntitySelector& selector : call.arguments)
    if (std::optional<std::string> far = far_point_warning(mesh, selector)) warnings.push_back(std::move(*far));
  if (call.name == "fs" && call.arguments.size() == 1) {
    const std::vector<std::uint32_t> quads = selected_or_none(mesh, call.arguments[0]);
    if (quads.size() == 1 && face_shrink_allowed(mesh, QuadHandle(quads[0])))  // a refusal says it all
      if (const FaceShrinkObstacle obstacle = face_shrink_obstacle(mesh, QuadHandle(quads[0])))
        warnings.push_back(call.text + ": " + describe(obstacle));
  }
  return warnings;
}

}  // namespace hexdual
