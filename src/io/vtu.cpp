#include "hexdual/io/vtu.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <ostream>

#include "vertex_lists.h"

namespace hexdual {

void write_vtu(std::ostream& out, const HexMesh& mesh, const WriteOptions& options) {
  detail::write_vtu_lists(out, detail::export_vertex_lists(mesh, "VTU .vtu", options), options);
}

namespace detail {

namespace {

template <class Value, class Format>
void write_line(std::ostream& out, fmt::memory_buffer& buffer, const Value& value, Format format_one) {
  auto to = std::back_inserter(buffer);
  format_one(to, value);
  buffer.push_back('\n');
  flush_buffer(out, buffer, flush_threshold);
}

template <class Values, class Format>
void write_data_array(std::ostream& out, fmt::memory_buffer& buffer, std::string_view attributes, const Values& values,
                      Format format_one) {
  auto to = std::back_inserter(buffer);
  fmt::format_to(to, "        <DataArray {} format=\"ascii\">\n", attributes);
  for (std::size_t i = 0; i < values.size(); ++i) write_line(out, buffer, values[i], format_one);
  fmt::format_to(to, "        </DataArray>\n");
}

}  // namespace

void write_vtu_lists(std::ostream& out, const HexMeshSource& lists, const WriteOptions& options) {
  constexpr int vtk_quad = 9;
  constexpr int vtk_hexahedron = 12;
  const WriteProgress progress(options, 1);
  fmt::memory_buffer buffer;
  auto to = std::back_inserter(buffer);
  const std::size_t n = lists.points.size();
  // Labelled quads (boundary faces) are quad cells after the hexes; the label array covers both.
  const std::size_t hexes = lists.hexes.size();
  const std::size_t m = hexes + lists.faces.size();
  std::vector<int> labels = lists.hex_labels;
  labels.insert(labels.end(), lists.face_labels.begin(), lists.face_labels.end());
  auto write_int = [](auto& it, auto value) { fmt::format_to(it, "{}", value); };
  fmt::format_to(to,
                 "<?xml version=\"1.0\"?>\n"
                 "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                 "  <UnstructuredGrid>\n"
                 "    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n",
                 n, m);
  // The file's numbers (as ParaView's Exodus reader names them), when the mesh carries any.
  constexpr std::array<const char*, 2> vtu_type_names{"Int32", "Int64"};
  auto write_numbers = [&](std::string_view name, const std::vector<std::uint64_t>& numbers) {
    if (!numbers.empty() && integer_type_for(numbers) != IntegerType::none)
      write_data_array(out, buffer, fmt::format("type=\"{}\" Name=\"{}\"", vtu_type_names[static_cast<int>(integer_type_for(numbers))], name), numbers, write_int);
  };
  fmt::format_to(to, "      <PointData Scalars=\"label\">\n");
  write_data_array(out, buffer, "type=\"Int32\" Name=\"label\"", lists.point_labels, write_int);
  write_numbers(node_numbers_name, point_numbers_to_write(lists));
  fmt::format_to(to, "      </PointData>\n      <CellData Scalars=\"label\">\n");
  write_data_array(out, buffer, "type=\"Int32\" Name=\"label\"", labels, write_int);
  write_numbers(element_numbers_name, cell_numbers_to_write(lists));
  fmt::format_to(to, "      </CellData>\n      <Points>\n");
  write_data_array(out, buffer, "type=\"Float64\" NumberOfComponents=\"3\"", lists.points,
                   [](auto& it, const Vec3& p) { fmt::format_to(it, "{} {} {}", p.x(), p.y(), p.z()); });
  fmt::format_to(to, "      </Points>\n      <Cells>\n");
  auto write_corners = [](auto& it, const auto& corners) { fmt::format_to(it, "{}", fmt::join(corners, " ")); };
  fmt::format_to(to, "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  for (const auto& h : lists.hexes) write_line(out, buffer, h, write_corners);
  for (const auto& f : lists.faces) write_line(out, buffer, f, write_corners);
  fmt::format_to(to, "        </DataArray>\n");
  std::vector<std::size_t> offsets(m);
  for (std::size_t i = 0; i < m; ++i) offsets[i] = i < hexes ? 8 * (i + 1) : 8 * hexes + 4 * (i + 1 - hexes);
  write_data_array(out, buffer, "type=\"Int64\" Name=\"offsets\"", offsets, write_int);
  std::vector<int> types(hexes, vtk_hexahedron);
  types.resize(m, vtk_quad);
  write_data_array(out, buffer, "type=\"UInt8\" Name=\"types\"", types, write_int);
  fmt::format_to(to, "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
  flush_buffer(out, buffer);
  progress.finish();
}

}  // namespace detail

}  // namespace hexdual
