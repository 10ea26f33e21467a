// The dual: sheets (classes of edges linked by "opposite edge in a quad"), chords (classes of quads linked by
// "opposite quad in a hex"), how sheets cross, and sheet diagrams as SVG or Graphviz text.
#include <pybind11/stl.h>

#include <memory>
#include <stdexcept>

#include "bindings.h"
#include "convert.h"
#include "hexdual/dual/hex_dual.h"
#include "hexdual/dual/sheet_diagram.h"
#include "hexdual/dual/sheet_diagram_svg.h"

namespace hexdual::python {

namespace {

// A dual as built from a mesh at one version; sheet_of, chord_of and diagrams need that version.
struct PythonDual {
  std::shared_ptr<const HexDual> dual;
  py::object mesh;  // keeps the PythonMesh alive
  std::uint64_t version = 0;
  // The lists as Python objects, made at the first access: `dual.sheets[i]` in a loop copies nothing.
  py::object sheets;
  py::object chords;

  [[nodiscard]] const PythonMesh& fresh_mesh(const char* what) const {
    const auto& m = mesh.cast<const PythonMesh&>();
    if (m.version() != version)
      throw std::runtime_error(std::string(what) + ": the mesh has changed since this dual was built; call "
                               "mesh.dual() again");
    return m;
  }
  [[nodiscard]] SheetId sheet_id(const py::handle& given) const {
    const std::uint32_t id = plain_id(given, "sheet");
    if (id >= dual->sheets().size()) throw py::index_error("sheet " + std::to_string(id) + " does not exist");
    return SheetId(id);
  }
  [[nodiscard]] ChordId chord_id(const py::handle& given) const {
    const std::uint32_t id = plain_id(given, "chord");
    if (id >= dual->chords().size()) throw py::index_error("chord " + std::to_string(id) + " does not exist");
    return ChordId(id);
  }
};

}  // namespace
}  // namespace hexdual::python

HEXDUAL_REFUSE_UNINITIALISED(hexdual::python::PythonDual)

namespace hexdual::python {
namespace {

PythonDual build_dual(const py::object& mesh) {
  const auto& m = mesh.cast<const PythonMesh&>();
  return {std::make_shared<const HexDual>(HexDual::build(m.mesh().topology())), mesh, m.version(), {}, {}};
}

SheetDiagram diagram(const PythonDual& d, const py::object& sheet) {
  const PythonMesh& m = d.fresh_mesh("sheet diagram");
  return build_sheet_diagram(m.mesh().topology(), *d.dual, d.sheet_id(sheet));
}

}  // namespace

void bind_dual(py::module_& m, MeshClass& mesh) {
  py::class_<Sheet>(m, "Sheet", "A dual surface: a class of edges linked by \"opposite edge in a quad\".")
      .def_property_readonly("id", [](const Sheet& s) { return s.id.index(); })
      .def_property_readonly("edges", [](const Sheet& s) { return id_array(s.edges); }, "Its edges, ascending.")
      .def_property_readonly("hexes", [](const Sheet& s) { return id_array(s.hexes); }, "The hexes it crosses, ascending.")
      .def_property_readonly("quads", [](const Sheet& s) { return id_array(s.quads); }, "The quads it crosses, ascending.")
      .def_readonly("meets_boundary", &Sheet::meets_boundary)
      .def_readonly("self_intersecting", &Sheet::self_intersecting)
      .def_readonly("self_touching", &Sheet::self_touching)
      .def_readonly("boundary_loops", &Sheet::boundary_loops, "Boundary curves of the sheet as a surface.")
      .def_readonly("euler_characteristic", &Sheet::euler_characteristic, "V - E + F of the sheet as a surface.")
      .def_readonly("orientable", &Sheet::orientable, "Two-sided (False for a Moebius band).")
      .def("__repr__", [](const Sheet& s) {
        return "<hexdual.Sheet " + std::to_string(s.id.index()) + ": " + std::to_string(s.edges.size()) + " edges, " +
               std::to_string(s.hexes.size()) + " hexes>";
      });
  py::class_<Chord>(m, "Chord", "A dual curve: a class of quads linked by \"opposite quad in a hex\".")
      .def_property_readonly("id", [](const Chord& c) { return c.id.index(); })
      .def_property_readonly("quads", [](const Chord& c) { return id_array(c.quads); },
                             "Its quads in order along it; hexes[i] lies between quads[i] and quads[i+1].")
      .def_property_readonly("hexes", [](const Chord& c) { return id_array(c.hexes); })
      .def_readonly("closed", &Chord::closed, "A cycle, meeting no boundary.")
      .def_readonly("self_intersecting", &Chord::self_intersecting)
      .def_property_readonly("sheets", [](const Chord& c) { return py::make_tuple(c.sheets[0].index(), c.sheets[1].index()); },
                             "The two sheets it lies on (equal where a sheet crosses itself).")
      .def("__repr__", [](const Chord& c) {
        return "<hexdual.Chord " + std::to_string(c.id.index()) + ": " + std::to_string(c.quads.size()) + " quads" +
               (c.closed ? ", closed>" : ">");
      });
  py::class_<PythonDual>(m, "Dual", R"doc(The sheets and chords of a mesh, numbered canonically (sheets by their
smallest edge, chords by their smallest quad), as built by Mesh.dual(). Its sheets and chords stay readable
after the mesh changes; sheet_of, chord_of and diagrams need the mesh as it was.)doc")
      .def_property_readonly("num_sheets", [](const PythonDual& d) { return d.dual->num_sheets(); })
      .def_property_readonly("num_chords", [](const PythonDual& d) { return d.dual->num_chords(); })
      .def_property_readonly("sheets", [](PythonDual& d) {
             if (!d.sheets) d.sheets = py::tuple(py::cast(d.dual->sheets()));
             return d.sheets;
           }, "Every sheet, by id (a tuple).")
      .def_property_readonly("chords", [](PythonDual& d) {
             if (!d.chords) d.chords = py::tuple(py::cast(d.dual->chords()));
             return d.chords;
           }, "Every chord, by id (a tuple).")
      .def("sheet", [](const PythonDual& d, const py::object& id) { return d.dual->sheet(d.sheet_id(id)); }, py::arg("id"))
      .def("chord", [](const PythonDual& d, const py::object& id) { return d.dual->chord(d.chord_id(id)); }, py::arg("id"))
      .def("sheet_of", [](const PythonDual& d, const py::object& edge) {
             return d.dual->sheet_of(live<EdgeHandle>(d.fresh_mesh("sheet_of").mesh(), edge)).index();
           }, py::arg("edge"), "The id of the sheet the edge belongs to.")
      .def("chord_of", [](const PythonDual& d, const py::object& quad) {
             return d.dual->chord_of(live<QuadHandle>(d.fresh_mesh("chord_of").mesh(), quad)).index();
           }, py::arg("quad"), "The id of the chord the quad belongs to.")
      .def("crossings", [](const PythonDual& d) {
             py::list list;
             for (const SheetCrossing& c : d.dual->crossings()) list.append(py::make_tuple(c.first.index(), c.second.index(), id_list(c.chords)));
             return list;
           }, "Each pair of sheets that cross, (first, second, chords along which they cross); first == second "
              "for a sheet crossing itself.")
      .def("sheet_diagram_svg", [](const PythonDual& d, const py::object& sheet, int width, int height, bool labels) {
             if (width < 1 || height < 1) throw py::value_error("sheet_diagram_svg: width and height must be >= 1");
             SvgOptions options;
             options.width = width;
             options.height = height;
             options.labels = labels;
             return sheet_diagram_svg(diagram(d, sheet), options);
           }, py::arg("sheet"), py::arg("width") = 600, py::arg("height") = 600, py::arg("labels") = true,
           "The sheet's diagram (the sheet seen as a surface, drawn in the plane) as an SVG picture.")
      .def("sheet_diagram_dot", [](const PythonDual& d, const py::object& sheet) { return sheet_diagram_dot(diagram(d, sheet)); },
           py::arg("sheet"), "The sheet's diagram as Graphviz text.")
      .def("__repr__", [](const PythonDual& d) {
        return "<hexdual.Dual: " + std::to_string(d.dual->num_sheets()) + " sheets, " + std::to_string(d.dual->num_chords()) + " chords>";
      });
  mesh.def("dual", [](const py::object& self) { return build_dual(self); },
           "The sheets and chords of the mesh as it is now (built in time linear in the mesh).");
}

}  // namespace hexdual::python
