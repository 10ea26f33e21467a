// VTU export of the dual: the mesh with its sheets, the sheet surfaces, the chord curves.
#include "hexdual/dual/dual_export.h"

#include <fmt/format.h>

#include <array>
#include <cstdint>
#include <deque>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "hexdual/dual/sheet_diagram.h"
#include "hexdual/io/write_file_atomically.h"

namespace hexdual {

namespace {

constexpr int vtk_line = 3;
constexpr int vtk_quad = 9;
constexpr int vtk_hexahedron = 12;

// One VTU piece: points, cells of any types, integer cell data.
struct VtuPiece {
  std::vector<Vec3> points;
  std::vector<std::int64_t> connectivity;
  std::vector<std::int64_t> offsets;
  std::vector<int> types;
  std::deque<std::pair<std::string, std::vector<int>>> cell_data;  // a deque: data() references stay valid

  void add_cell(int type, std::initializer_list<std::int64_t> corners) {
    connectivity.insert(connectivity.end(), corners);
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    types.push_back(type);
  }
  std::vector<int>& data(const std::string& name) {
    for (auto& [existing, values] : cell_data) {
      if (existing == name) return values;
    }
    return cell_data.emplace_back(name, std::vector<int>{}).second;
  }
};

template <class Values>
void write_array(std::string& text, std::string_view attributes, const Values& values) {
  auto to = std::back_inserter(text);
  fmt::format_to(to, "        <DataArray {} format=\"ascii\">\n", attributes);
  for (const auto& value : values) fmt::format_to(to, "{}\n", value);
  fmt::format_to(to, "        </DataArray>\n");
}

void write_piece(std::ostream& out, const VtuPiece& piece) {
  std::string text;
  auto to = std::back_inserter(text);
  fmt::format_to(to,
                 "<?xml version=\"1.0\"?>\n"
                 "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                 "  <UnstructuredGrid>\n"
                 "    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n      <CellData>\n",
                 piece.points.size(), piece.types.size());
  for (const auto& [name, values] : piece.cell_data) {
    write_array(text, fmt::format("type=\"Int32\" Name=\"{}\"", name), values);
  }
  fmt::format_to(to, "      </CellData>\n      <Points>\n");
  fmt::format_to(to, "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (const Vec3& p : piece.points) fmt::format_to(to, "{} {} {}\n", p.x(), p.y(), p.z());
  fmt::format_to(to, "        </DataArray>\n      </Points>\n      <Cells>\n");
  write_array(text, "type=\"Int64\" Name=\"connectivity\"", piece.connectivity);
  write_array(text, "type=\"Int64\" Name=\"offsets\"", piece.offsets);
  write_array(text, "type=\"UInt8\" Name=\"types\"", piece.types);
  fmt::format_to(to, "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
  out << text;
}

int sheet_number(const HexDual& dual, EdgeHandle e) {
  if (!e.is_valid()) return -1;
  const SheetId s = dual.sheet_of(e);
  return s.is_valid() ? static_cast<int>(s.index()) : -1;
}

}  // namespace

void write_dual_mesh_vtu(std::ostream& out, const HexMesh& mesh, const HexDual& dual) {
  const HexTopology& topology = mesh.topology();
  VtuPiece piece;
  std::vector<std::int64_t> point_of(topology.vertex_capacity(), -1);
  for (VertexHandle v : topology.vertices()) {
    point_of[v.index()] = static_cast<std::int64_t>(piece.points.size());
    piece.points.push_back(mesh.position(v));
  }
  auto& labels = piece.data("label");
  std::array<std::vector<int>*, 3> sheets{&piece.data("sheet_0"), &piece.data("sheet_1"), &piece.data("sheet_2")};
  for (HexHandle h : topology.hexes()) {
    const auto c = topology.hex_vertices(h);
    auto p = [&](int i) { return point_of[c[static_cast<std::size_t>(i)].index()]; };
    piece.add_cell(vtk_hexahedron, {p(0), p(1), p(2), p(3), p(4), p(5), p(6), p(7)});
    labels.push_back(mesh.hex_label(h));
    const auto edges = hex_edges(topology, h);
    for (int d = 0; d < 3; ++d) {
      sheets[d]->push_back(sheet_number(dual, edges[static_cast<std::size_t>(reference_edges_in_direction(d)[0])]));
    }
  }
  write_piece(out, piece);
}

void write_sheet_surfaces_vtu(std::ostream& out, const HexMesh& mesh, const HexDual& dual) {
  const HexTopology& topology = mesh.topology();
  VtuPiece piece;
  std::unordered_map<std::uint32_t, std::int64_t> midpoint_of;  // by edge index
  auto midpoint = [&](EdgeHandle e) {
    const auto [found, inserted] = midpoint_of.try_emplace(e.index(), static_cast<std::int64_t>(piece.points.size()));
    if (inserted) piece.points.push_back(mesh.centroid(e));
    return found->second;
  };
  auto& sheet_ids = piece.data("sheet");
  auto& hex_ids = piece.data("hex");
  auto& directions = piece.data("direction");
  for (HexHandle h : topology.hexes()) {
    const auto edges = hex_edges(topology, h);
    for (int d = 0; d < 3; ++d) {
      const auto ring = reference_edges_in_direction(d);
      std::array<EdgeHandle, 4> side;
      for (int i = 0; i < 4; ++i) side[i] = edges[static_cast<std::size_t>(ring[i])];
      if (!side[0] || !side[1] || !side[2] || !side[3]) continue;
      piece.add_cell(vtk_quad, {midpoint(side[0]), midpoint(side[1]), midpoint(side[2]), midpoint(side[3])});
      sheet_ids.push_back(sheet_number(dual, side[0]));
      hex_ids.push_back(static_cast<int>(h.index()));
      directions.push_back(d);
    }
  }
  write_piece(out, piece);
}

void write_chord_curves_vtu(std::ostream& out, const HexMesh& mesh, const HexDual& dual) {
  VtuPiece piece;
  auto& chord_ids = piece.data("chord");
  auto& steps = piece.data("step");
  auto& closed = piece.data("closed");
  for (const Chord& chord : dual.chords()) {
    const auto first = static_cast<std::int64_t>(piece.points.size());
    for (std::size_t i = 0; i < chord.quads.size(); ++i) {
      piece.points.push_back(mesh.centroid(chord.quads[i]));
      if (i < chord.hexes.size()) piece.points.push_back(mesh.centroid(chord.hexes[i]));
    }
    const auto last = static_cast<std::int64_t>(piece.points.size()) - 1;
    const std::int64_t end = chord.closed ? last + 1 : last;  // a closed chord returns to its first quad
    for (std::int64_t p = first; p < end; ++p) {
      piece.add_cell(vtk_line, {p, p + 1 <= last ? p + 1 : first});
      chord_ids.push_back(static_cast<int>(chord.id.index()));
      steps.push_back(static_cast<int>(p - first));
      closed.push_back(chord.closed ? 1 : 0);
    }
  }
  write_piece(out, piece);
}

DualExportPaths dual_export_paths(const std::filesystem::path& prefix) {
  std::filesystem::path base = prefix;
  if (base.extension() == ".vtu") base.replace_extension();
  const std::string stem = base.string();
  return {stem + ".vtu", stem + "_sheets.vtu", stem + "_chords.vtu"};
}

DualExportPaths write_dual_vtu(const std::filesystem::path& prefix, const HexMesh& mesh, const HexDual& dual) {
  require_dual_of(mesh.topology(), dual, "write_dual_vtu");
  const DualExportPaths paths = dual_export_paths(prefix);
  const std::array<StreamToWrite, 3> files{
      StreamToWrite{paths.mesh, [&](std::ostream& out) { write_dual_mesh_vtu(out, mesh, dual); }},
      StreamToWrite{paths.sheets, [&](std::ostream& out) { write_sheet_surfaces_vtu(out, mesh, dual); }},
      StreamToWrite{paths.chords, [&](std::ostream& out) { write_chord_curves_vtu(out, mesh, dual); }}};
  write_streams_atomically(files);  // the three together or none
  return paths;
}

}  // namespace hexdual
