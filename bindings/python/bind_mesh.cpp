// hexdual.Mesh: counts, ids, positions, labels and incidences of a mesh; reading, writing and generating.
#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "bindings.h"
#include "convert.h"
#include "hexdual/generate/bern_flip.h"
#include "hexdual/generate/grid.h"
#include "hexdual/io/read_mesh_isolated.h"
#include "hexdual/mesh/build_hex_mesh.h"
#include "hexdual/ops/operation_call.h"
#include "mesh_pickle.h"
#include "python_mesh.h"

namespace hexdual::python {

namespace {

py::dict report_dict(const ReadReport& report) {
  py::dict d;
  d["format"] = text(report.format);
  py::dict skipped;
  for (const auto& [what, count] : report.skipped) skipped[text(what)] = count;
  d["skipped"] = skipped;
  py::dict named;
  for (const auto& [name, label] : report.named_labels) named[text(name)] = label;
  d["named_labels"] = named;
  d["hex_element_type"] = text(report.hex_element_type);
  return d;
}

// One value per live entity of a kind, in id order, as a numpy array.
template <class T, class Handles, class Value>
py::array_t<T> per_entity(const Handles& handles, std::size_t count, const Value& value) {
  py::array_t<T> array(static_cast<py::ssize_t>(count));
  T* out = array.mutable_data();
  for (const auto h : handles) *out++ = static_cast<T>(value(h));
  return array;
}

// The corners of every live quad (4) or hex (8), in id order, as rows of vertex ids.
template <std::size_t Corners, class Handles, class CornersOf>
py::array_t<std::uint32_t> corner_rows(const Handles& handles, std::size_t count, const CornersOf& corners_of) {
  py::array_t<std::uint32_t> array({static_cast<py::ssize_t>(count), static_cast<py::ssize_t>(Corners)});
  std::uint32_t* out = array.mutable_data();
  for (const auto h : handles)
    for (const VertexHandle v : corners_of(h)) *out++ = v.index();
  return array;
}

py::array_t<double> positions_of(const HexMesh& mesh) {
  py::array_t<double> array({static_cast<py::ssize_t>(mesh.topology().num_vertices()), py::ssize_t{3}});
  auto rows = array.mutable_unchecked<2>();
  py::ssize_t i = 0;
  for (VertexHandle v : mesh.topology().vertices()) {
    for (int k = 0; k < 3; ++k) rows(i, k) = mesh.position(v)[k];
    ++i;
  }
  return array;
}

Vec3 finite_point(const std::array<double, 3>& xyz, const char* what) {
  const Vec3 p(xyz[0], xyz[1], xyz[2]);
  if (!p.allFinite()) throw py::value_error(std::string(what) + ": a coordinate is not finite");
  return p;
}

void set_positions(PythonMesh& self, const py::array_t<double, py::array::c_style | py::array::forcecast>& array) {
  const std::size_t n = self.mesh().topology().num_vertices();
  if (array.ndim() != 2 || array.shape(1) != 3 || static_cast<std::size_t>(array.shape(0)) != n)
    throw py::value_error("set_positions: expected an array of shape (" + std::to_string(n) + ", 3), one row per "
                          "vertex in the order of vertex_ids()");
  const auto rows = array.unchecked<2>();
  for (py::ssize_t i = 0; i < rows.shape(0); ++i)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(rows(i, k)))
        throw py::value_error("set_positions: row " + std::to_string(i) + " has a coordinate that is not finite");
  bool changes = false;  // the same positions again are no step, as a label set to its value is none
  py::ssize_t row = 0;
  for (VertexHandle v : self.mesh().topology().vertices()) {
    changes = changes || self.mesh().position(v) != Vec3(rows(row, 0), rows(row, 1), rows(row, 2));
    ++row;
  }
  if (!changes) return;
  self.edit("set positions", [&](HexMesh& mesh) {
    py::ssize_t i = 0;
    for (VertexHandle v : mesh.topology().vertices()) {
      mesh.set_position(v, Vec3(rows(i, 0), rows(i, 1), rows(i, 2)));
      ++i;
    }
    return 0;
  });
}

// The live vertices numbered densely (rows of the points), and each live hex's corners by those rows.
py::tuple to_arrays(const HexMesh& mesh) {
  const HexTopology& t = mesh.topology();
  std::vector<std::int64_t> row(t.vertex_capacity(), -1);
  std::int64_t next = 0;
  for (VertexHandle v : t.vertices()) row[v.index()] = next++;
  py::array_t<std::int64_t> hexes({static_cast<py::ssize_t>(t.num_hexes()), py::ssize_t{8}});
  auto h_rows = hexes.mutable_unchecked<2>();
  py::ssize_t i = 0;
  for (HexHandle h : t.hexes()) {
    const auto corners = t.hex_vertices(h);
    for (int k = 0; k < 8; ++k) h_rows(i, k) = row[corners[k].index()];
    ++i;
  }
  return py::make_tuple(positions_of(mesh), hexes);
}

PythonMesh from_arrays(const py::array_t<double, py::array::c_style | py::array::forcecast>& points,
                       const py::object& corners, const std::optional<std::vector<int>>& hex_labels,
                       const std::optional<std::vector<int>>& vertex_labels) {
  // A list too, with the dtype numpy infers; ensure() clears numpy's error on a ragged list.
  const py::array corner_indices = py::array::ensure(corners);
  if (!corner_indices) throw py::value_error("from_arrays: hexes must be an array of shape (m, 8): rows of 8 corner indices");
  // Indices as floats would be truncated by a cast: 2.7 is no corner index.
  const char kind = corner_indices.dtype().kind();
  if (corner_indices.size() > 0 && kind != 'i' && kind != 'u')
    throw py::type_error("from_arrays: hexes must hold integer corner indices, not " +
                         py::str(corner_indices.dtype()).cast<std::string>());
  const auto hexes = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(corner_indices);
  if (!hexes) throw py::value_error("from_arrays: hexes must be an array of shape (m, 8): rows of 8 corner indices");
  if (points.ndim() != 2 || points.shape(1) != 3) throw py::value_error("from_arrays: points must have shape (n, 3)");
  if (hexes.ndim() != 2 || hexes.shape(1) != 8) throw py::value_error("from_arrays: hexes must have shape (m, 8)");
  HexMeshSource source;
  const auto p = points.unchecked<2>();
  for (py::ssize_t i = 0; i < p.shape(0); ++i) {
    const Vec3 point(p(i, 0), p(i, 1), p(i, 2));
    if (!point.allFinite())
      throw py::value_error("from_arrays: point " + std::to_string(i) + " has a coordinate that is not finite");
    source.points.push_back(point);
  }
  const auto h = hexes.unchecked<2>();
  for (py::ssize_t i = 0; i < h.shape(0); ++i) {
    std::array<std::uint32_t, 8> corners{};
    for (int k = 0; k < 8; ++k) {
      if (h(i, k) < 0 || h(i, k) >= p.shape(0))
        throw py::value_error("from_arrays: hex " + std::to_string(i) + " has corner index " + std::to_string(h(i, k)) +
                              ", but there are " + std::to_string(p.shape(0)) + " points");
      corners[k] = static_cast<std::uint32_t>(h(i, k));
    }
    source.hexes.push_back(corners);
  }
  if (hex_labels) source.hex_labels = *hex_labels;
  if (vertex_labels) source.point_labels = *vertex_labels;
  BuildResult built = build_hex_mesh(std::move(source));
  ReadReport report;
  report.findings = std::move(built.findings);
  return {std::move(built.mesh), std::move(report)};
}

PythonMesh read(const std::filesystem::path& path, const std::function<void(double)>& progress) {
  (void)format_for_path(path);  // an unknown extension is a ValueError, whether or not the file exists
  // A path that cannot be looked at is the OSError of its errno (FileNotFoundError, NotADirectoryError,
  // PermissionError), raised here: the reader may run in a child process, which could not say why.
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    const int reason = errno;
    const py::object os_error = py::module_::import("builtins").attr("OSError");
    PyErr_SetObject(os_error.ptr(), py::make_tuple(reason, text(std::strerror(reason)), text(path.string())).ptr());
    throw py::error_already_set();
  }
  ReadOptions options;
  options.progress = interruptible(progress);
  // HDF5 (netCDF-4 Exodus) can crash or hang on a damaged file: such files are read in a child process.
  ReadResult result = read_mesh_isolated(path, options);
  return {std::move(result.mesh), std::move(result.report)};
}

void write(const PythonMesh& self, const std::filesystem::path& path, bool binary) {
  if (binary && format_for_path(path) != MeshFormat::vtk)
    throw py::value_error("write: binary=True is for legacy VTK .vtk files, not " + path.filename().string());
  WriteOptions options = self.write_options();
  options.binary = binary;
  std::vector<std::string> warnings;
  options.warning = [&](const std::string& message) { warnings.push_back(message); };
  write_mesh(path, self.mesh(), options);
  for (const std::string& message : warnings) warn(path.string() + ": " + message);
}

PythonMesh grid(int nx, int ny, int nz, const std::array<double, 3>& spacing, const std::array<double, 3>& origin,
                double jitter, std::uint64_t seed, bool label_sides) {
  GridOptions options;
  options.nx = nx;
  options.ny = ny;
  options.nz = nz;
  options.spacing = finite_point(spacing, "grid: spacing");
  options.origin = finite_point(origin, "grid: origin");
  options.jitter = jitter;
  options.seed = seed;
  options.label_sides = label_sides;
  return PythonMesh(make_grid(options));
}

template <class H>
void bind_labels(py::class_<PythonMesh>& mesh, const char* get_name, const char* set_name, int (HexMesh::*get)(H) const,
                 void (HexMesh::*set)(H, int)) {
  mesh.def(get_name, [get](const PythonMesh& self, const py::object& id) { return (self.mesh().*get)(live<H>(self.mesh(), id)); },
           py::arg("id"), "The entity's integer label (0 unless set: a MEDIT ref, a Gmsh physical tag, an Abaqus set).");
  mesh.def(
      set_name,
      [get, set, set_name](PythonMesh& self, const py::object& id, int label) {
        const H h = live<H>(self.mesh(), id);
        if ((self.mesh().*get)(h) == label) return;  // nothing changes: no step
        self.edit(std::string(set_name) + " " + std::to_string(h.index()), [&](HexMesh& m) {
          (m.*set)(h, label);
          return 0;
        });
      },
      py::arg("id"), py::arg("label"), "Sets the entity's label; one step of the history (none if it is unchanged).");
}

}  // namespace

MeshClass bind_mesh(py::module_& m) {
  py::class_<PythonMesh> mesh(m, "Mesh", R"doc(
A hex mesh: explicit vertices, edges, quads and hexes, each named by an integer id (its handle), with a
position per vertex and an integer label per vertex, quad and hex. Ids stay valid through edits until
compact(); an edit (an operation, a flip, smoothing, set_positions) is one step of the history that undo()
and redo() walk. It holds states that are not cell complexes, exactly: two quads on one vertex set, two hexes
sharing 5 quads (what an atomic pillow leaves).)doc");
  mesh.def(py::init([](const PythonMesh& other) { return PythonMesh(other); }), py::arg("other"),
           "A copy of another mesh, with an empty history.")
      .def("copy", [](const PythonMesh& self) { return PythonMesh(self); }, "A copy with an empty history.")
      .def("__copy__", [](const PythonMesh& self) { return PythonMesh(self); })
      .def("__deepcopy__", [](const PythonMesh& self, const py::dict&) { return PythonMesh(self); }, py::arg("memo"))
      .def(
          "__reduce__",
          [](const PythonMesh& self) {
            // hexdual._mesh_from_state (Python, so that pickle can name it) rebuilds it: every protocol works.
            return py::make_tuple(py::module_::import("hexdual").attr("_mesh_from_state"),
                                  py::make_tuple(pickled_state(self)));
          },
          "Pickling: the mesh as .ovm text with the names and numbers of its file; it comes back as copy() then "
          "compact() would leave it (docs/python.md).")
      .def_static("from_arrays", &from_arrays, py::arg("points"), py::arg("hexes"), py::arg("hex_labels") = py::none(),
                  py::arg("vertex_labels") = py::none(),
                  "A mesh of points (n, 3) and hexes (m, 8, corner indices in VTK order), every adjacency built "
                  "(hexes that repeat a corner are left out, with a finding in source_findings).")
      .def_property_readonly("num_vertices", [](const PythonMesh& s) { return s.mesh().topology().num_vertices(); },
                             "How many vertices are live (ids may run higher until compact()).")
      .def_property_readonly("num_edges", [](const PythonMesh& s) { return s.mesh().topology().num_edges(); },
                             "How many edges are live.")
      .def_property_readonly("num_quads", [](const PythonMesh& s) { return s.mesh().topology().num_quads(); },
                             "How many quads are live (the two quads an atomic pillow leaves on one vertex set count twice).")
      .def_property_readonly("num_hexes", [](const PythonMesh& s) { return s.mesh().topology().num_hexes(); },
                             "How many hexes are live.")
      .def("vertex_ids", [](const PythonMesh& s) { return id_array(s.mesh().topology().vertices()); },
           "The ids of the live vertices, ascending: the row order of positions().")
      .def("edge_ids", [](const PythonMesh& s) { return id_array(s.mesh().topology().edges()); },
           "The ids of the live edges, ascending.")
      .def("quad_ids", [](const PythonMesh& s) { return id_array(s.mesh().topology().quads()); },
           "The ids of the live quads, ascending.")
      .def("hex_ids", [](const PythonMesh& s) { return id_array(s.mesh().topology().hexes()); },
           "The ids of the live hexes, ascending: the order of quality() and hex_labels().")
      .def("positions", [](const PythonMesh& s) { return positions_of(s.mesh()); },
           "The live vertices' positions, (num_vertices, 3), in the order of vertex_ids() (a copy).")
      .def("set_positions", &set_positions, py::arg("positions"),
           "Moves every live vertex (rows in the order of vertex_ids()); one step of the history.")
      .def("position", [](const PythonMesh& s, const py::object& v) { return to_tuple(s.mesh().position(live<VertexHandle>(s.mesh(), v))); },
           py::arg("vertex"), "The vertex's position (x, y, z); IndexError for an id that is not live.")
      .def(
          "set_position",
          [](PythonMesh& s, const py::object& v, const std::array<double, 3>& xyz) {
            const VertexHandle vertex = live<VertexHandle>(s.mesh(), v);
            const Vec3 p = finite_point(xyz, "set_position");
            s.edit("set position of vertex " + std::to_string(vertex.index()), [&](HexMesh& mesh) {
              mesh.set_position(vertex, p);
              return 0;
            });
          },
          py::arg("vertex"), py::arg("position"),
          "Moves one vertex (finite coordinates only); one step of the history.")
      .def("to_arrays", [](const PythonMesh& s) { return to_arrays(s.mesh()); },
           "(points, hexes): the live vertices as rows (vertex_ids() order) and each live hex's 8 corners as row "
           "indices, as meshio and numpy-based tools take them.")
      .def("edge_vertices", [](const PythonMesh& s, const py::object& e) { return id_list(s.mesh().topology().edge_vertices(live<EdgeHandle>(s.mesh(), e))); },
           py::arg("edge"), "The edge's 2 vertices.")
      .def("quad_vertices", [](const PythonMesh& s, const py::object& q) { return id_list(s.mesh().topology().quad_vertices(live<QuadHandle>(s.mesh(), q))); },
           py::arg("quad"), "The quad's 4 vertices in cyclic order.")
      .def("quad_edges", [](const PythonMesh& s, const py::object& q) { return id_list(s.mesh().topology().quad_edges(live<QuadHandle>(s.mesh(), q))); },
           py::arg("quad"), "The quad's 4 edges; edge i joins vertex i and vertex i+1.")
      .def("quad_hexes", [](const PythonMesh& s, const py::object& q) {
             py::list hexes;
             for (HexHandle h : s.mesh().topology().quad_hexes(live<QuadHandle>(s.mesh(), q)))
               if (h.is_valid()) hexes.append(h.index());
             return hexes;
           },
           py::arg("quad"), "The 1 or 2 hexes on the quad (none for a quad on no hex).")
      .def("hex_vertices", [](const PythonMesh& s, const py::object& h) { return id_list(s.mesh().topology().hex_vertices(live<HexHandle>(s.mesh(), h))); },
           py::arg("hex"), "The hex's 8 vertices in VTK order.")
      .def("hex_quads", [](const PythonMesh& s, const py::object& h) { return id_list(s.mesh().topology().hex_quads(live<HexHandle>(s.mesh(), h))); },
           py::arg("hex"), "The hex's 6 quads by local face number (x-, x+, y-, y+, z-, z+ of VTK's reference hex).")
      .def("edges_at_vertex", [](const PythonMesh& s, const py::object& v) { return id_list(s.mesh().topology().edges_at_vertex(live<VertexHandle>(s.mesh(), v))); },
           py::arg("vertex"), "The edges that end at the vertex, in no particular order.")
      .def("quads_at_edge", [](const PythonMesh& s, const py::object& e) {
             const HexTopology& t = s.mesh().topology();
             const EdgeHandle edge = live<EdgeHandle>(s.mesh(), e);
             const EdgeStar star = t.edge_star(edge);
             return star.complete ? id_list(star.quads) : id_list(t.quads_at_edge(edge));
           },
           py::arg("edge"),
           "The quads around the edge in cyclic order (on the boundary a fan from one boundary quad to the "
           "other); in no particular order at a non-manifold edge, where no cyclic order exists.")
      .def("hexes_at_vertex", [](const PythonMesh& s, const py::object& v) { return id_list(s.mesh().topology().hexes_at_vertex(live<VertexHandle>(s.mesh(), v))); },
           py::arg("vertex"), "The hexes that have the vertex as a corner, each once.")
      .def("boundary_quads", [](const PythonMesh& s) { return id_array(s.mesh().topology().boundary_quads()); },
           "The quads on exactly one hex.")
      .def("centroid", [](const PythonMesh& s, const std::string& selector) {
             const EntitySelector chosen = parse_selector(selector);
             if (!chosen.id) throw py::value_error("centroid: give an entity by id, e.g. \"quad:12\"");
             switch (chosen.kind) {
               case EntityKind::vertex: return to_tuple(s.mesh().position(live<VertexHandle>(s.mesh(), *chosen.id)));
               case EntityKind::edge: return to_tuple(s.mesh().centroid(live<EdgeHandle>(s.mesh(), *chosen.id)));
               case EntityKind::quad: return to_tuple(s.mesh().centroid(live<QuadHandle>(s.mesh(), *chosen.id)));
               case EntityKind::hex: break;
             }
             return to_tuple(s.mesh().centroid(live<HexHandle>(s.mesh(), *chosen.id)));
           }, py::arg("entity"), "The mean of an entity's corners, e.g. centroid(\"quad:12\").")
      .def("select", [](const PythonMesh& s, const std::string& selector) {
             const EntitySelector resolved = resolve_file_number(s.mesh(), parse_selector(selector), s.vertex_numbers(), s.hex_numbers());
             return select_entities(s.mesh(), resolved);
           }, py::arg("selector"),
           "The ids a selector names: \"quad:12\", \"quad@x,y,z\" (every quad at the least centroid distance), "
           "\"hex#1017\" (the input file's number).")
      .def("vertex_labels", [](const PythonMesh& s) {
             const HexMesh& m = s.mesh();
             return per_entity<int>(m.topology().vertices(), m.topology().num_vertices(), [&](VertexHandle v) { return m.vertex_label(v); });
           }, "Each live vertex's label, in the order of vertex_ids().")
      .def("quad_labels", [](const PythonMesh& s) {
             const HexMesh& m = s.mesh();
             return per_entity<int>(m.topology().quads(), m.topology().num_quads(), [&](QuadHandle q) { return m.quad_label(q); });
           }, "Each live quad's label (a boundary condition, a named surface), in the order of quad_ids().")
      .def("hex_labels", [](const PythonMesh& s) {
             const HexMesh& m = s.mesh();
             return per_entity<int>(m.topology().hexes(), m.topology().num_hexes(), [&](HexHandle h) { return m.hex_label(h); });
           }, "Each live hex's label, in the order of hex_ids().")
      .def("quad_vertex_array", [](const PythonMesh& s) {
             const HexTopology& t = s.mesh().topology();
             return corner_rows<4>(t.quads(), t.num_quads(), [&](QuadHandle q) { return t.quad_vertices(q); });
           }, "Each live quad's 4 vertex ids in cyclic order, (num_quads, 4), in the order of quad_ids().")
      .def("hex_vertex_array", [](const PythonMesh& s) {
             const HexTopology& t = s.mesh().topology();
             return corner_rows<8>(t.hexes(), t.num_hexes(), [&](HexHandle h) { return t.hex_vertices(h); });
           }, "Each live hex's 8 vertex ids in VTK order, (num_hexes, 8), in the order of hex_ids().")
      .def("vertex_file_number", [](const PythonMesh& s, const py::object& v) { return s.vertex_file_number(live<VertexHandle>(s.mesh(), v)); },
           py::arg("vertex"), "The number the input file gives the vertex (an Abaqus node number...), or None.")
      .def("hex_file_number", [](const PythonMesh& s, const py::object& h) { return s.hex_file_number(live<HexHandle>(s.mesh(), h)); },
           py::arg("hex"),
           "The number the input file gives the hex (an Abaqus element number...), or None for a hex made since; "
           "a hex an operation replaced by a changed copy hands its number on to the copy.")
      .def("write", &write, py::arg("path"), py::arg("binary") = false,
           "Writes the mesh in the format its extension names (.mesh .vtk .vtu .msh .inp .ovm .exo), all or "
           "nothing, with the names and numbers of the file it was read from. Raises UnrepresentableError for "
           "a state the format cannot hold; what the format cannot keep as given is a UserWarning.")
      .def_property_readonly("source", [](const PythonMesh& s) { return report_dict(s.source()); },
                             "What the file it was read from held besides the mesh: format, skipped sections or "
                             "cell types, named labels, the element type.")
      .def_property_readonly("source_findings", [](const PythonMesh& s) { return s.source_findings(); },
                             "Findings of the read (or from_arrays) that made the mesh, until its first edit.")
      .def("undo", &PythonMesh::undo, "Undoes the newest step exactly, ids included; IndexError when there is none.")
      .def("redo", &PythonMesh::redo, "Redoes the newest undone step; IndexError when there is none.")
      .def_property_readonly("can_undo", &PythonMesh::can_undo, "Whether undo() has a step to undo.")
      .def_property_readonly("can_redo", &PythonMesh::can_redo, "Whether redo() has an undone step to redo.")
      .def_property_readonly("history", &PythonMesh::history, "The applied steps, oldest first.")
      .def("compact", [](PythonMesh& s) { return id_maps(s.compact()); },
           "Renumbers densely; returns old id -> new id arrays (-1 for deleted ids). Clears the history.")
      .def("__repr__", [](const PythonMesh& s) {
        const HexTopology& t = s.mesh().topology();
        return "<hexdual.Mesh: " + std::to_string(t.num_vertices()) + " vertices, " + std::to_string(t.num_edges()) +
               " edges, " + std::to_string(t.num_quads()) + " quads, " + std::to_string(t.num_hexes()) + " hexes>";
      });
  bind_labels<VertexHandle>(mesh, "vertex_label", "set_vertex_label", &HexMesh::vertex_label, &HexMesh::set_vertex_label);
  bind_labels<QuadHandle>(mesh, "quad_label", "set_quad_label", &HexMesh::quad_label, &HexMesh::set_quad_label);
  bind_labels<HexHandle>(mesh, "hex_label", "set_hex_label", &HexMesh::hex_label, &HexMesh::set_hex_label);

  m.def("_mesh_from_state", &mesh_from_pickled_state, py::arg("state"),
        "The mesh of a state Mesh.__reduce__ made (what unpickling calls). Raises ValueError for anything else.");
  m.def("read", &read, py::arg("path"), py::arg("progress") = nullptr,
        "Reads a mesh in the format its extension names (.mesh .vtk .msh .inp .ovm .exo .e .ex2 .g). Raises "
        "ParseError naming the file and line. progress, if given, is called with the fraction read. An HDF5 "
        "(netCDF-4) file is read in a child process, so that a damaged one raises RuntimeError instead of "
        "crashing the interpreter; progress is then called with 0 until it is read.");
  m.def("grid", &grid, py::arg("nx"), py::arg("ny"), py::arg("nz"), py::arg("spacing") = std::array<double, 3>{1, 1, 1},
        py::arg("origin") = std::array<double, 3>{0, 0, 0}, py::arg("jitter") = 0.0, py::arg("seed") = 0,
        py::arg("label_sides") = false,
        "A structured nx x ny x nz block of hexes; jitter (a fraction of the spacing, below 1/6) moves interior "
        "vertices; label_sides labels the boundary quads 1..6 by side (x-, x+, y-, y+, z-, z+).");
  m.def("flip_side", [](const std::string& name) { return PythonMesh(make_bern_flip_side(name)); }, py::arg("name"),
        "One side of one of Bern's six flips, built from the 4-cube: \"30\" (1 hex), \"03\" (7), \"20\", \"02\", "
        "\"10\", \"01\", \"21\", \"12\", \"11a\", \"11b\", \"00a\", \"00b\".");
  m.def("flip_side_names", &bern_flip_side_names);
  m.def("other_flip_side", [](const std::string& name) { return std::string(bern_flip_other_side(name)); }, py::arg("name"),
        "The side across the flip: \"30\" -> \"03\", \"11a\" -> \"11b\"...");
  return mesh;
}

}  // namespace hexdual::python
