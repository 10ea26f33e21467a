// HexMesh: a hex mesh with geometry, the topology kernel plus a position per vertex and integer labels.
//
// Every vertex has a position (created with it) and a label (MEDIT's "ref", a Gmsh physical tag), every
// quad and hex a label; labels default to 0, cost nothing until one is not 0, and survive compaction. A
// quad's label is what files call a boundary face's ref or tag (a boundary condition, a named surface).
// Edits go through HexMesh so that the per-vertex, per-quad and per-hex data always line up with the
// kernel's handles; read-only topology is topology().
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "hexdual/topology/hex_topology.h"

namespace hexdual {

using Vec3 = Eigen::Vector3d;

class EditLog;

class HexMesh {
 public:
  HexMesh() = default;
  /// A copy records nothing into the original's log (it has none attached).
  HexMesh(const HexMesh& other) = default;
  HexMesh(HexMesh&& other) noexcept = default;
  /// Assigning to a mesh is one edit: with a log attached (a journal step), it is recorded as replace_with
  /// is, so that undo brings the old mesh back, and the log stays attached. Without one, a plain copy or move.
  HexMesh& operator=(const HexMesh& other);
  HexMesh& operator=(HexMesh&& other);
  ~HexMesh() = default;

  [[nodiscard]] const HexTopology& topology() const { return topology_; }

  /// A mesh of an already built kernel, for builders (build_hex_mesh): a position per vertex slot and,
  /// unless empty, a label per vertex slot, per hex slot and per quad slot. Throws std::invalid_argument on
  /// sizes that do not match the kernel's capacities.
  [[nodiscard]] static HexMesh from_parts(HexTopology topology, std::vector<Vec3> positions,
                                          std::vector<int> vertex_labels, std::vector<int> hex_labels,
                                          std::vector<int> quad_labels = {});

  // ---- geometry and labels ----------------------------------------------------------------------------
  // Readers take live handles and do not check them (as HexTopology's accessors): a dead or foreign handle
  // reads past the arrays. The setters check: they throw TopologyError for a handle that is not live.
  [[nodiscard]] const Vec3& position(VertexHandle v) const { return positions_[v.index()]; }
  void set_position(VertexHandle v, const Vec3& p);
  [[nodiscard]] int vertex_label(VertexHandle v) const { return vertex_labels_.empty() ? 0 : vertex_labels_[v.index()]; }
  void set_vertex_label(VertexHandle v, int label);
  [[nodiscard]] int hex_label(HexHandle h) const { return hex_labels_.empty() ? 0 : hex_labels_[h.index()]; }
  void set_hex_label(HexHandle h, int label);
  [[nodiscard]] int quad_label(QuadHandle q) const { return quad_labels_.empty() ? 0 : quad_labels_[q.index()]; }
  void set_quad_label(QuadHandle q, int label);
  /// Whether some vertex (hex, quad) has a label other than 0.
  [[nodiscard]] bool has_vertex_labels() const { return !vertex_labels_.empty(); }
  [[nodiscard]] bool has_hex_labels() const { return !hex_labels_.empty(); }
  [[nodiscard]] bool has_quad_labels() const { return !quad_labels_.empty(); }

  /// The 8 corner positions of h in VTK order.
  [[nodiscard]] std::array<Vec3, 8> hex_corners(HexHandle h) const;
  /// Mean of the corners of an edge, quad or hex.
  [[nodiscard]] Vec3 centroid(EdgeHandle e) const;
  [[nodiscard]] Vec3 centroid(QuadHandle q) const;
  [[nodiscard]] Vec3 centroid(HexHandle h) const;

  // ---- edits (see HexTopology for preconditions) ------------------------------------------------------
  VertexHandle add_vertex(const Vec3& position, int label = 0);
  EdgeHandle add_edge(VertexHandle a, VertexHandle b);
  QuadHandle add_quad(const std::array<VertexHandle, 4>& v, const std::array<EdgeHandle, 4>& e, int label = 0);
  HexHandle add_hex(const std::array<VertexHandle, 8>& v, const std::array<QuadHandle, 6>& q, int label = 0);
  void replace_hex_quad(HexHandle h, int face, QuadHandle q);
  /// Records in the attached log, if any, that quad `now` takes the place of quad `old`, which the same
  /// run deletes (a face rebuilt on new vertices), so that `now` gets `old`'s label; changes nothing.
  void record_quad_successor(QuadHandle old, QuadHandle now);
  /// Records in the attached log, if any, that carry_quad_labels has read the records before this one, so
  /// that a later carry reads only those after it; changes nothing.
  void record_labels_carried();
  void delete_vertex(VertexHandle v);
  void delete_edge(EdgeHandle e);
  void delete_quad(QuadHandle q);
  void delete_hex(HexHandle h);
  void reserve(std::size_t vertices, std::size_t edges, std::size_t quads, std::size_t hexes);
  /// Renumbers densely (see HexTopology::compact). Not recorded in an edit log: throws std::logic_error,
  /// changing nothing, while a log is attached (a journal step: its records would name other entities).
  CompactionMap compact();

  /// Bring back deleted entities under their old handles (see HexTopology::revive_*): for undo.
  void revive_vertex(VertexHandle v, const Vec3& position, int label);
  void revive_edge(EdgeHandle e, VertexHandle a, VertexHandle b);
  void revive_quad(QuadHandle q, const std::array<VertexHandle, 4>& v, const std::array<EdgeHandle, 4>& e,
                   int label);
  void revive_hex(HexHandle h, const std::array<VertexHandle, 8>& v, const std::array<QuadHandle, 6>& q, int label);
  /// Gives back the trailing slots of deleted entities, none below `floor` (HexTopology::release_deleted_tail,
  /// whose condition on `floor` holds here too), with their positions and labels: a rolled-back run hands
  /// out the same handles next. Not recorded.
  void release_deleted_tail(const HexTopology::Capacities& floor);

  /// Replaces the whole mesh (kernel, positions, labels) by `replacement`, as one edit: an attached log
  /// keeps the state it replaced, so that undo brings it back. For an edit that remakes every entity
  /// (refine_uniformly), which would otherwise log each one.
  void replace_with(HexMesh replacement);
  /// Exchanges everything but the attached logs with `other` (allocates nothing). For undo and redo of a
  /// replacement; not recorded.
  void swap_contents(HexMesh& other) noexcept;

  /// Attaches a log that records every edit from now on (nullptr detaches). The mesh does not own it.
  void set_edit_log(EditLog* log) { log_.log = log; }
  [[nodiscard]] EditLog* edit_log() const { return log_; }

  /// Bytes held by the kernel, the positions and the labels (capacity): for memory benchmarks.
  [[nodiscard]] std::size_t memory_bytes() const;

 private:
  HexTopology topology_;
  std::vector<Vec3> positions_;
  // Labels are stored only once some label is not 0 (most meshes have none): empty means all 0.
  std::vector<int> vertex_labels_;
  std::vector<int> hex_labels_;
  std::vector<int> quad_labels_;
  // A copy of a mesh does not record into the original's log.
  struct LogPointer {
    EditLog* log = nullptr;
    LogPointer() = default;
    LogPointer(EditLog* l) : log(l) {}  // NOLINT(google-explicit-constructor)
    LogPointer(const LogPointer&) {}
    LogPointer& operator=(const LogPointer&) { return *this; }
    LogPointer(LogPointer&&) noexcept = default;
    LogPointer& operator=(LogPointer&&) noexcept = default;
    operator EditLog*() const { return log; }  // NOLINT(google-explicit-constructor)
  };
  LogPointer log_;
};

}  // namespace hexdual
