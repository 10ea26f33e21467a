#include "hexdual/io/vtu.h"

#include <fmt/format.h>

#include <ostream>

#include "vertex_lists.h"

namespace hexdual {

void write_vtu(std::ostream& out, const HexMesh& mesh, const WriteOptions& options) {
  detail::write_vtu_lists(out, detail::export_vertex_lists(mesh, "VTU .vtu"), options);
}

namespace detail {

namespace {

template <class Values, class Format>
void write_data_array(std::ostream& out, fmt::memory_buffer& buffer, std::string_view attributes, const Values& values,
                      Format format_one) {
  auto to = std::back_inserter(buffer);
  fmt::format_to(to, "        <DataArray {} format=\"ascii\">\n", attributes);
  for (std::size_t i = 0; i < values.size(); ++i) {
    format_one(to, values[i]);
    buffer.push_back('\n');
    flush_buffer(out, buffer, flush_threshold);
  }
  fmt::format_to(to, "        </DataArray>\n");
}

}  // namespace

void write_vtu_lists(std::ostream& out, const HexMeshSource& lists, const WriteOptions& options) {
  constexpr int vtk_hexahedron = 12;
  const WriteProgress progress(options, 1);
  fmt::memory_buffer buffer;
  auto to = std::back_inserter(buffer);
  const std::size_t n = lists.points.size();
  const std::size_t m = lists.hexes.size();
  auto write_int = [](auto& it, auto value) { fmt::format_to(it, "{}", value); };
  fmt::format_to(to,
                 "<?xml version=\"1.0\"?>\n"
                 "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                 "  <UnstructuredGrid>\n"
                 "    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n",
                 n, m);
  fmt::format_to(to, "      <PointData Scalars=\"label\">\n");
  write_data_array(out, buffer, "type=\"Int32\" Name=\"label\"", lists.point_labels, write_int);
  fmt::format_to(to, "      </PointData>\n      <CellData Scalars=\"label\">\n");
  write_data_array(out, buffer, "type=\"Int32\" Name=\"label\"", lists.hex_labels, write_int);
  fmt::format_to(to, "      </CellData>\n      <Points>\n");
  write_data_array(out, buffer, "type=\"Float64\" NumberOfComponents=\"3\"", lists.points,
                   [](auto& it, const Vec3& p) { fmt::format_to(it, "{} {} {}", p.x(), p.y(), p.z()); });
  fmt::format_to(to, "      </Points>\n      <Cells>\n");
  write_data_array(out, buffer, "type=\"Int64\" Name=\"connectivity\"", lists.hexes, [](auto& it, const auto& h) {
    fmt::format_to(it, "{} {} {} {} {} {} {} {}", h[0], h[1], h[2], h[3], h[4], h[5], h[6], h[7]);
  });
  std::vector<std::size_t> offsets(m);
  for (std::size_t i = 0; i < m; ++i) offsets[i] = 8 * (i + 1);
  write_data_array(out, buffer, "type=\"Int64\" Name=\"offsets\"", offsets, write_int);
  write_data_array(out, buffer, "type=\"UInt8\" Name=\"types\"", std::vector<int>(m, vtk_hexahedron), write_int);
  fmt::format_to(to, "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
  flush_buffer(out, buffer);
  progress.finish();
}

}  // namespace detail

}  // namespace hexdual
