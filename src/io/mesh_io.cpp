#include "hexdual/io/mesh_io.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <span>
#include <sstream>
#include <system_error>
#include <tuple>

#include "hexdual/io/exodus.h"
#include "hexdual/io/file_error.h"
#include "hexdual/io/gmsh.h"
#include "hexdual/io/abaqus.h"
#include "hexdual/io/medit.h"
#include "hexdual/io/ovm.h"
#include "hexdual/io/vtk.h"
#include "hexdual/io/vtu.h"
#include "hexdual/io/write_file_atomically.h"
#include "hexdual/topology/hex_reference_element.h"
#include "vertex_lists.h"

namespace hexdual {

namespace {

std::string located_message(const std::string& source, std::size_t line, const std::string& message) {
  if (line == 0) return fmt::format("{}: {}", source, message);
  return fmt::format("{}:{}: {}", source, line, message);
}

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

const char* format_name(MeshFormat format) {
  switch (format) {
    case MeshFormat::medit: return "MEDIT .mesh";
    case MeshFormat::vtk: return "legacy VTK .vtk";
    case MeshFormat::vtu: return "VTU .vtu";
    case MeshFormat::gmsh: return "Gmsh .msh";
    case MeshFormat::abaqus: return "Abaqus .inp";
    case MeshFormat::ovm: return "OpenVolumeMesh .ovm";
    case MeshFormat::exodus: return "Exodus II .exo";
  }
  return "?";
}

// The names WriteOptions::label_names gives to labels the mesh has, as "STEEL (hex label 1)".
std::vector<std::string> names_in_use(const HexMesh& mesh, const LabelNames& names) {
  const HexTopology& t = mesh.topology();
  std::set<int> hexes, quads, vertices;  // the labels in use, read once
  if (!names.hexes.empty())
    for (HexHandle h : t.hexes()) hexes.insert(mesh.hex_label(h));
  if (!names.quads.empty())
    for (QuadHandle q : t.quads()) quads.insert(mesh.quad_label(q));
  if (!names.vertices.empty())
    for (VertexHandle v : t.vertices()) vertices.insert(mesh.vertex_label(v));
  std::vector<std::string> in_use;
  for (const auto& [by_label, kind, used] : {std::tuple{&names.hexes, "hex", &hexes}, std::tuple{&names.quads, "quad", &quads},
                                             std::tuple{&names.vertices, "vertex", &vertices}})
    for (const auto& [label, name] : *by_label)
      if (used->contains(label)) in_use.push_back(fmt::format("{} ({} label {})", name, kind, label));
  return in_use;
}

// MEDIT, VTK, VTU and OVM files hold labels but no names for them: say which names are not written.
void warn_of_names_not_written(MeshFormat format, const HexMesh& mesh, const WriteOptions& options) {
  if (!options.warning || options.label_names.empty()) return;
  if (format != MeshFormat::medit && format != MeshFormat::vtk && format != MeshFormat::vtu && format != MeshFormat::ovm)
    return;
  const std::vector<std::string> names = names_in_use(mesh, options.label_names);
  if (names.empty()) return;
  options.warning(fmt::format("the names of labels are not written, since {} files have none: {} (Abaqus .inp, "
                              "Gmsh .msh and Exodus .exo keep them)",
                              format_name(format), fmt::join(names, ", ")));
}

std::string read_whole_file(const std::filesystem::path& path) {
  if (std::filesystem::is_directory(path))
    throw FileError(path, fmt::format("'{}' is a folder, not a mesh file", path.string()), EISDIR);
  // A device (/dev/zero, a terminal) never ends or is no file; a pipe is read to its end.
  std::error_code status_error;
  const std::filesystem::file_status status = std::filesystem::status(path, status_error);
  if (!status_error && (std::filesystem::is_character_file(status) || std::filesystem::is_block_file(status) ||
                        std::filesystem::is_socket(status)))
    throw FileError(path, fmt::format("'{}' is a device, not a mesh file", path.string()));
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int refused = errno;
    throw FileError(path, fmt::format("cannot open '{}' for reading: {}", path.string(), std::strerror(refused)), refused);
  }
  std::string text;
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (!error && size > 0) {
    text.resize(static_cast<std::size_t>(size));
    in.read(text.data(), static_cast<std::streamsize>(size));
    text.resize(static_cast<std::size_t>(in.gcount()));
  }
  // Whatever the size said (a pipe, a growing file), read on to the end.
  in.clear();
  text.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) {
    const int failed = errno != 0 ? errno : EIO;
    throw FileError(path, fmt::format("cannot read '{}': {}", path.string(), std::strerror(failed)), failed);
  }
  return text;
}

// Sorted vertex indices: the identity of an entity in a vertex-list format.
template <std::size_t N>
std::array<std::uint32_t, N> sorted_indices(const std::array<VertexHandle, N>& vertices) {
  std::array<std::uint32_t, N> key;
  for (std::size_t i = 0; i < N; ++i) key[i] = vertices[i].index();
  std::sort(key.begin(), key.end());
  return key;
}

template <std::size_t N>
std::string joined(const std::array<VertexHandle, N>& vertices) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) out += fmt::format("{}{}", i ? " " : "", vertices[i].index());
  return out;
}

void find_orphans(const HexTopology& t, std::vector<std::string>& problems) {
  for (QuadHandle q : t.quads())
    if (t.num_quad_hexes(q) == 0)
      problems.push_back(fmt::format(
          "quad {} (vertices {}) is on no hex: a vertex-list format stores only hexes; write .ovm to keep it",
          q.index(), joined(t.quad_vertices(q))));
  for (EdgeHandle e : t.edges())
    if (t.edge_valence(e) == 0) {
      const auto v = t.edge_vertices(e);
      problems.push_back(fmt::format(
          "edge {} (vertices {} {}) is on no quad: a vertex-list format stores only hexes; write .ovm to keep it",
          e.index(), v[0].index(), v[1].index()));
    }
}

void find_duplicate_quads(const HexTopology& t, std::vector<std::string>& problems) {
  std::vector<std::pair<std::array<std::uint32_t, 4>, QuadHandle>> keys;
  keys.reserve(t.num_quads());
  for (QuadHandle q : t.quads()) keys.emplace_back(sorted_indices(t.quad_vertices(q)), q);
  std::sort(keys.begin(), keys.end());
  for (std::size_t i = 1; i < keys.size(); ++i)
    if (keys[i].first == keys[i - 1].first)
      problems.push_back(fmt::format(
          "quads {} and {} lie on the same vertices ({}): a vertex-list format cannot tell them apart; write "
          ".ovm to keep them",
          keys[i - 1].second.index(), keys[i].second.index(), joined(t.quad_vertices(keys[i - 1].second))));
}

void find_duplicate_edges(const HexTopology& t, std::vector<std::string>& problems) {
  std::vector<std::pair<std::array<std::uint32_t, 2>, EdgeHandle>> keys;
  keys.reserve(t.num_edges());
  for (EdgeHandle e : t.edges()) {
    const auto v = t.edge_vertices(e);
    keys.push_back({{std::min(v[0].index(), v[1].index()), std::max(v[0].index(), v[1].index())}, e});
  }
  std::sort(keys.begin(), keys.end());
  for (std::size_t i = 1; i < keys.size(); ++i)
    if (keys[i].first == keys[i - 1].first)
      problems.push_back(fmt::format(
          "edges {} and {} join the same vertices ({} {}): a vertex-list format cannot tell them apart; write "
          ".ovm to keep them",
          keys[i - 1].second.index(), keys[i].second.index(), keys[i].first[0], keys[i].first[1]));
}

}  // namespace

ParseError::ParseError(std::string source, std::size_t line, const std::string& message)
    : std::runtime_error(located_message(source, line, message)),
      source_(std::move(source)),
      line_(line),
      message_(message) {}

MeshFormat format_for_path(const std::filesystem::path& path) {
  if (path.empty()) throw std::invalid_argument("the mesh file name is empty");
  const std::string ext = lower_extension(path);
  if (ext == ".mesh") return MeshFormat::medit;
  if (ext == ".vtk") return MeshFormat::vtk;
  if (ext == ".vtu") return MeshFormat::vtu;
  if (ext == ".msh") return MeshFormat::gmsh;
  if (ext == ".inp") return MeshFormat::abaqus;
  if (ext == ".ovm") return MeshFormat::ovm;
  if (ext == ".exo" || ext == ".e" || ext == ".ex2" || ext == ".g") return MeshFormat::exodus;
  throw std::invalid_argument(fmt::format(
      "'{}': unknown mesh file extension '{}' (hexdual reads .mesh, .vtk, .msh, .inp, .ovm and Exodus II .exo .e .ex2 "
      ".g, and writes these and .vtu)",
      path.string(), ext));
}

bool can_read(MeshFormat format) { return format != MeshFormat::vtu; }

ReadResult read_mesh(const std::filesystem::path& path, const ReadOptions& options) {
  const MeshFormat format = format_for_path(path);
  if (!can_read(format))
    throw std::invalid_argument(fmt::format("'{}': {} files can be written but not read", path.string(), format_name(format)));
  const std::string text = read_whole_file(path);
  const std::string source = path.string();
  switch (format) {
    case MeshFormat::medit: return read_medit(text, source, options);
    case MeshFormat::vtk: return read_vtk(text, source, options);
    case MeshFormat::gmsh: return read_gmsh(text, source, options);
    case MeshFormat::abaqus: {
      ReadOptions with_includes = options;
      if (!with_includes.open_included)
        with_includes.open_included = [folder = path.parent_path()](const std::string& name) {
          const std::filesystem::path named(name);
          return read_whole_file(named.is_absolute() ? named : folder / named);
        };
      return read_abaqus(text, source, with_includes);
    }
    case MeshFormat::ovm: return read_ovm(text, source, options);
    case MeshFormat::exodus: return read_exodus(text, source, options);
    case MeshFormat::vtu: break;
  }
  throw std::logic_error("read_mesh: unhandled format");
}

void write_mesh(const std::filesystem::path& path, const HexMesh& mesh, const WriteOptions& options) {
  const MeshFormat format = format_for_path(path);
  // Every reader refuses a coordinate that is not finite: such a file would not read back.
  for (VertexHandle v : mesh.topology().vertices())
    if (!mesh.position(v).allFinite())
      throw UnrepresentableError(fmt::format("vertex {} has a coordinate that is not finite ({}, {}, {}): no file "
                                             "holding it can be read back; nothing was written",
                                             v.index(), mesh.position(v).x(), mesh.position(v).y(), mesh.position(v).z()));
  if (format == MeshFormat::ovm) {
    write_stream_atomically(path, [&](std::ostream& out) { write_ovm(out, mesh, options); });
    warn_of_names_not_written(format, mesh, options);
    return;
  }
  if (format == MeshFormat::exodus) return write_exodus(path, mesh, options);  // refuses before any file is made
  // Refuse before the file is touched.
  const HexMeshSource lists = detail::export_vertex_lists(mesh, format_name(format), options);
  write_stream_atomically(path, [&](std::ostream& out) {
    switch (format) {
      case MeshFormat::medit: detail::write_medit_lists(out, lists, options); break;
      case MeshFormat::vtk: detail::write_vtk_lists(out, lists, options); break;
      case MeshFormat::vtu: detail::write_vtu_lists(out, lists, options); break;
      case MeshFormat::gmsh: detail::write_gmsh_lists(out, lists, options); break;
      case MeshFormat::abaqus: detail::write_abaqus_lists(out, lists, options); break;
      case MeshFormat::ovm: case MeshFormat::exodus: break;
    }
  });
  warn_of_names_not_written(format, mesh, options);
}

std::vector<std::string> representable_as_vertex_lists(const HexMesh& mesh) {
  std::vector<std::string> problems;
  const HexTopology& t = mesh.topology();
  find_orphans(t, problems);
  find_duplicate_quads(t, problems);
  find_duplicate_edges(t, problems);
  return problems;
}

namespace detail {

// The numbers to write for the live entities `live` (handle indices, in order): `given`'s, and for the
// entities it does not cover the numbers after the largest it gives (live or not); 1, 2, ... when it has no noun or its numbers
// of the live entities are not distinct and positive.
FileNumbers numbers_to_write(const FileNumbers& given, const std::vector<std::uint32_t>& live) {
  FileNumbers dense{given.noun, 1, {}};
  if (given.noun.empty()) return dense;
  FileNumbers numbered{given.noun, 0, {}};
  numbered.numbers.reserve(live.size());
  // New entities are numbered after every number given, a deleted entity's too: an outside reference to
  // a number never reaches another entity.
  std::uint64_t largest = 0;
  for (std::uint64_t number : given.numbers)
    if (number != FileNumbers::none) largest = std::max(largest, number);
  largest = std::max(largest, given.retired);
  const bool bounded = given.numbers.empty() && given.count != 0 && given.count != FileNumbers{}.count;
  if (bounded && given.first <= std::numeric_limits<std::uint64_t>::max() - (given.count - 1))
    largest = given.first + (given.count - 1);
  for (std::uint32_t i : live) {
    const std::uint64_t number = given.covers(i) ? given.number(i) : 0;
    if (given.covers(i) && number == 0) return dense;
    numbered.numbers.push_back(number);
    largest = std::max(largest, number);
  }
  std::vector<std::uint64_t> sorted = numbered.numbers;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i] != 0 && sorted[i] == sorted[i - 1]) return dense;
  const auto uncovered = static_cast<std::uint64_t>(std::count(numbered.numbers.begin(), numbered.numbers.end(), 0));
  if (largest > std::numeric_limits<std::uint64_t>::max() - uncovered) return dense;  // no room after the largest
  for (std::uint64_t& number : numbered.numbers)
    if (number == 0) number = ++largest;
  return numbered;
}

HexMeshSource export_vertex_lists(const HexMesh& mesh, std::string_view format_name, const WriteOptions& options) {
  const std::vector<std::string> problems = representable_as_vertex_lists(mesh);
  if (!problems.empty()) {
    constexpr std::size_t shown = 10;
    std::string message = fmt::format("cannot write this mesh as {}: ", format_name);
    for (std::size_t i = 0; i < std::min(shown, problems.size()); ++i) message += (i ? "; " : "") + problems[i];
    if (problems.size() > shown) message += fmt::format("; and {} more", problems.size() - shown);
    throw UnrepresentableError(message);
  }
  const HexTopology& t = mesh.topology();
  HexMeshSource lists;
  std::vector<std::uint32_t> dense(t.vertex_capacity(), 0);
  lists.points.reserve(t.num_vertices());
  lists.point_labels.reserve(t.num_vertices());
  for (VertexHandle v : t.vertices()) {
    dense[v.index()] = static_cast<std::uint32_t>(lists.points.size());
    lists.points.push_back(mesh.position(v));
    lists.point_labels.push_back(mesh.vertex_label(v));
  }
  lists.hexes.reserve(t.num_hexes());
  lists.hex_labels.reserve(t.num_hexes());
  for (HexHandle h : t.hexes()) {
    std::array<std::uint32_t, 8> corners;
    const auto vertices = t.hex_vertices(h);
    for (int i = 0; i < 8; ++i) corners[i] = dense[vertices[i].index()];
    lists.hexes.push_back(corners);
    lists.hex_labels.push_back(mesh.hex_label(h));
  }
  {
    std::vector<std::uint32_t> live;
    live.reserve(t.num_vertices());
    for (VertexHandle v : t.vertices()) live.push_back(v.index());
    lists.point_numbers = numbers_to_write(options.vertex_numbers, live);
    live.clear();
    for (HexHandle h : t.hexes()) live.push_back(h.index());
    lists.hex_numbers = numbers_to_write(options.hex_numbers, live);
  }
  if (mesh.has_quad_labels()) {
    for (QuadHandle q : t.quads()) {
      if (mesh.quad_label(q) == 0) continue;
      // As the face of its (first) hex: outward on the boundary. Every quad is on a hex here.
      const HexHandle h = t.quad_hexes(q)[0];
      const auto quads = t.hex_quads(h);
      const auto face = static_cast<int>(std::find(quads.begin(), quads.end(), q) - quads.begin());
      const auto vertices = t.hex_vertices(h);
      std::array<std::uint32_t, 4> corners;
      for (int i = 0; i < 4; ++i) corners[i] = dense[vertices[reference_hex::face_corners[face][i]].index()];
      lists.faces.push_back(corners);
      lists.face_labels.push_back(mesh.quad_label(q));
    }
  }
  return lists;
}

std::vector<std::uint64_t> point_numbers_to_write(const HexMeshSource& lists) {
  std::vector<std::uint64_t> numbers;
  if (lists.point_numbers.noun.empty()) return numbers;
  numbers.reserve(lists.points.size());
  for (std::size_t i = 0; i < lists.points.size(); ++i) numbers.push_back(lists.point_numbers.number(i));
  return numbers;
}

std::vector<std::uint64_t> cell_numbers_to_write(const HexMeshSource& lists) {
  std::vector<std::uint64_t> numbers;
  if (lists.hex_numbers.noun.empty()) return numbers;
  numbers.reserve(lists.hexes.size() + lists.faces.size());
  for (std::size_t i = 0; i < lists.hexes.size(); ++i) numbers.push_back(lists.hex_numbers.number(i));
  std::uint64_t largest = numbers.empty() ? 0 : *std::max_element(numbers.begin(), numbers.end());
  if (largest > std::numeric_limits<std::uint64_t>::max() - lists.faces.size()) return {};
  for (std::size_t i = 0; i < lists.faces.size(); ++i) numbers.push_back(++largest);
  return numbers;
}

ReadResult build_read_result(HexMeshSource&& source, ReadReport report, const std::string& file) {
  if (source.hexes.empty() && !source.points.empty()) {  // an empty file is an empty mesh; this is no hex mesh
    std::string skipped;
    for (const auto& [what, count] : report.skipped) skipped += fmt::format("{}{} x {}", skipped.empty() ? "" : ", ", count, what);
    throw ParseError(file, 0, fmt::format("the file has {} points but no hexahedron: not a hex mesh{}", source.points.size(),
                                          skipped.empty() ? "" : " (read past: " + skipped + ")"));
  }
  for (std::size_t i = 0; i < source.points.size(); ++i)
    if (!source.points[i].allFinite())
      throw ParseError(file, 0, fmt::format("{} has a coordinate that is not finite ({}, {}, {})",
                                            source.point_numbers.covers(i) ? source.point_numbers.name(i) : "point " + std::to_string(i),
                                            source.points[i].x(), source.points[i].y(), source.points[i].z()));
  // The largest 64-bit number marks "no number" (FileNumbers::none): a file cannot give it.
  for (const FileNumbers* numbers : {&source.point_numbers, &source.hex_numbers})
    if (std::find(numbers->numbers.begin(), numbers->numbers.end(), FileNumbers::none) != numbers->numbers.end())
      throw ParseError(file, 0, fmt::format("{} number {} is too large: hexdual keeps numbers up to {}", numbers->noun,
                                            FileNumbers::none, FileNumbers::none - 1));
  BuildResult built = build_hex_mesh(std::move(source));
  report.findings.insert(report.findings.end(), std::make_move_iterator(built.findings.begin()),
                         std::make_move_iterator(built.findings.end()));
  report.vertex_numbers = std::move(built.vertex_numbers);
  report.hex_numbers = std::move(built.hex_numbers);
  return ReadResult{std::move(built.mesh), std::move(report)};
}

}  // namespace detail

}  // namespace hexdual
