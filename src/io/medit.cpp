#include "hexdual/io/medit.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <optional>
#include <ostream>

#include "hexdual/topology/huge_pages.h"
#include "text_cursor.h"
#include "vertex_lists.h"

namespace hexdual {

namespace {

using detail::TextCursor;

// Sections read past: their keyword and the number of tokens in each entry (Dimension 3).
struct SkippedSection {
  std::string_view keyword;
  std::size_t tokens_per_entry;
};

constexpr std::array<SkippedSection, 25> skipped_sections{{
    {"Edges", 3},
    {"Triangles", 4},
    {"Tetrahedra", 5},
    {"Prisms", 7},
    {"Pyramids", 6},
    {"Corners", 1},
    {"Ridges", 1},
    {"RequiredVertices", 1},
    {"RequiredEdges", 1},
    {"RequiredTriangles", 1},
    {"RequiredQuadrilaterals", 1},
    {"RequiredTetrahedra", 1},
    {"RequiredHexahedra", 1},
    {"Normals", 3},
    {"Tangents", 3},
    {"NormalAtVertices", 2},
    {"TangentAtVertices", 2},
    {"NormalAtTriangleVertices", 3},
    {"NormalAtQuadrilateralVertices", 3},
    {"TangentAtEdgeVertices", 3},
    {"EdgesP2", 4},
    {"TrianglesP2", 7},
    {"QuadrilateralsQ2", 10},
    {"TetrahedraP2", 11},
    {"HexahedraQ2", 28},
}};

std::optional<SkippedSection> find_skipped_section(std::string_view keyword) {
  for (const SkippedSection& section : skipped_sections)
    if (detail::iequals(section.keyword, keyword)) return section;
  return std::nullopt;
}

// Links to the geometry, in MEDIT's singular names and libMeshb's plural ones. Their entries differ in
// size between the MEDIT manual and libMeshb's versions (VertexOnGeometricEdge: 3 numbers in MEDIT, 4 in
// libMeshb), so the size is taken from the first entry's line: 2 to 5 numbers.
constexpr std::array<std::string_view, 14> geometry_link_sections{{
    "VertexOnGeometricVertex", "VertexOnGeometricEdge", "VertexOnGeometricTriangle",
    "VertexOnGeometricQuadrilateral", "EdgeOnGeometricEdge", "TriangleOnGeometricTriangle",
    "TriangleOnGeometricQuadrilateral", "QuadrilateralOnGeometricTriangle", "QuadrilateralOnGeometricQuadrilateral",
    "VerticesOnGeometricVertices", "VerticesOnGeometricEdges", "VerticesOnGeometricTriangles",
    "VerticesOnGeometricQuadrilaterals", "EdgesOnGeometricEdges",
}};

std::optional<std::string_view> find_geometry_link_section(std::string_view keyword) {
  for (std::string_view section : geometry_link_sections)
    if (detail::iequals(section, keyword)) return section;
  return std::nullopt;
}

// The fewest bytes an entry of `tokens` single-character tokens can take.
constexpr std::size_t min_entry_bytes(std::size_t tokens) { return 2 * tokens - 1; }

bool looks_numeric(std::string_view token) {
  const char c = token.front();
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}

class MeditReader {
 public:
  MeditReader(std::string_view text, const std::string& source, const ReadOptions& options)
      : cursor_(text, source, options, '#') {}

  ReadResult read() {
    read_header();
    while (true) {
      const std::string_view keyword = cursor_.next_token();
      if (keyword.empty() || detail::iequals(keyword, "End")) break;
      read_section(keyword);
    }
    check_deferred_indices();
    name_entities();
    cursor_.finish_progress();
    report_.format = "medit";
    return detail::build_read_result(std::move(source_), std::move(report_), cursor_.source());
  }

 private:
  void read_header() {
    const std::string_view first = cursor_.next_token();
    if (first.empty()) cursor_.fail("empty file: not a MEDIT mesh");
    if (!detail::iequals(first, "MeshVersionFormatted"))
      cursor_.fail("not a MEDIT .mesh file: expected 'MeshVersionFormatted', found '" + TextCursor::printable(first) + "'");
    const auto version = cursor_.read_integer<int>("the MeshVersionFormatted number");
    if (version < 1 || version > 4) cursor_.fail("unknown MeshVersionFormatted " + std::to_string(version));
  }

  void read_section(std::string_view keyword) {
    if (detail::iequals(keyword, "Dimension")) return read_dimension();
    if (detail::iequals(keyword, "Vertices")) return read_vertices();
    if (detail::iequals(keyword, "Hexahedra")) return read_hexahedra();
    if (detail::iequals(keyword, "Quadrilaterals")) return read_quadrilaterals();
    if (const auto section = find_skipped_section(keyword)) return skip_section(*section);
    if (const auto section = find_geometry_link_section(keyword)) return skip_geometry_links(*section);
    if (detail::iequals(keyword, "Identifier") || detail::iequals(keyword, "Geometry")) return skip_string(keyword);
    if (!looks_numeric(keyword))
      cursor_.fail("unknown MEDIT keyword '" + TextCursor::printable(keyword) + "' (its entry size is unknown)");
    cursor_.fail("expected a MEDIT keyword, found '" + TextCursor::printable(keyword) +
                 "' (more entries than the section's count?)");
  }

  void read_dimension() {
    const auto dimension = cursor_.read_integer<int>("the dimension");
    if (dimension != 3) cursor_.fail("only Dimension 3 is supported, found Dimension " + std::to_string(dimension));
    dimension_seen_ = true;
  }

  void require_dimension(std::string_view keyword) {
    if (!dimension_seen_) cursor_.fail(std::string(keyword) + " before Dimension");
  }

  void read_vertices() {
    require_dimension("Vertices");
    if (vertices_seen_) cursor_.fail("a second Vertices section");
    vertices_seen_ = true;
    const std::size_t count = cursor_.read_count("the number of vertices", min_entry_bytes(4));
    reserve_with_huge_pages(source_.points, count);
    reserve_with_huge_pages(source_.point_labels, count);
    for (std::size_t i = 0; i < count; ++i) {
      const double x = cursor_.read_double("a vertex x coordinate");
      const double y = cursor_.read_double("a vertex y coordinate");
      const double z = cursor_.read_double("a vertex z coordinate");
      source_.points.emplace_back(x, y, z);
      source_.point_labels.push_back(cursor_.read_integer<int>("a vertex ref"));
    }
  }

  // Several Hexahedra sections (meshio writes one per cell block) are read one after the other.
  void read_hexahedra() {
    read_elements("Hexahedra", "hexahedron", source_.hexes, source_.hex_labels, hexahedra_line_);
  }

  // Boundary faces with their refs (boundary conditions): the refs become the labels of the mesh's quads on
  // the same vertices (build_hex_mesh reports a face that is no quad of a hex).
  void read_quadrilaterals() {
    read_elements("Quadrilaterals", "quadrilateral", source_.faces, source_.face_labels, quadrilaterals_line_);
  }

  // A section of elements of N corners and a ref each; `first_line` keeps the line of the first such section
  // (0 before it) for the indices checked at the end.
  template <std::size_t N>
  void read_elements(std::string_view keyword, const char* element, std::vector<std::array<std::uint32_t, N>>& elements,
                     std::vector<int>& refs, std::size_t& first_line) {
    require_dimension(keyword);
    if (first_line == 0) first_line = cursor_.line();
    const std::size_t count =
        cursor_.read_count("the number of " + std::string(keyword), min_entry_bytes(N + 1));
    const std::size_t first = elements.size();
    reserve_with_huge_pages(elements, first + count);
    reserve_with_huge_pages(refs, first + count);
    const std::string ref_what = "a " + std::string(element) + " ref";
    for (std::size_t i = first; i < first + count; ++i) {
      std::array<std::uint32_t, N> corners;
      for (auto& corner : corners) corner = read_vertex_index(element, i);
      elements.push_back(corners);
      refs.push_back(cursor_.read_integer<int>(ref_what));
    }
  }

  std::uint32_t read_vertex_index(const char* element, std::size_t number) {
    const auto index = cursor_.read_integer<std::int64_t>("a vertex index");
    if (index == 0)
      cursor_.fail(fmt::format("vertex index 0 in {} {}: MEDIT indices are 1-based", element, number + 1));
    if (index < 0) cursor_.fail(fmt::format("negative vertex index {} in {} {}", index, element, number + 1));
    const std::size_t limit = vertices_seen_ ? source_.points.size() : std::size_t{0xffffffffu};
    if (static_cast<std::uint64_t>(index) > limit)
      cursor_.fail(fmt::format("vertex index {} in {} {} is out of range: the file has {} vertices", index, element,
                               number + 1, source_.points.size()));
    return static_cast<std::uint32_t>(index - 1);
  }

  // Findings name entities as MEDIT numbers its sections, from 1; Quadrilaterals with ref 0 label nothing.
  void name_entities() {
    source_.point_numbers = {"vertex", 1, {}};
    source_.hex_numbers = {"hexahedron", 1, {}};
    source_.face_numbers = {"quadrilateral", 1, {}};
    const auto unlabelled = static_cast<std::size_t>(std::count(source_.face_labels.begin(), source_.face_labels.end(), 0));
    if (unlabelled > 0) report_.skipped["medit Quadrilaterals with ref 0"] += unlabelled;
  }

  // Hexahedra and Quadrilaterals may come before Vertices: their indices are then checked at the end.
  void check_deferred_indices() {
    check_deferred(source_.hexes, "hexahedron", hexahedra_line_);
    check_deferred(source_.faces, "quadrilateral", quadrilaterals_line_);
  }

  template <std::size_t N>
  void check_deferred(const std::vector<std::array<std::uint32_t, N>>& elements, const char* element,
                      std::size_t line) {
    for (std::size_t i = 0; i < elements.size(); ++i)
      for (std::uint32_t corner : elements[i])
        if (corner >= source_.points.size())
          cursor_.fail_at(line, fmt::format("vertex index {} in {} {} is out of range: the file has {} vertices",
                                            std::uint64_t{corner} + 1, element, i + 1, source_.points.size()));
  }

  // Identifier and Geometry hold one string, in double quotes on one line (or a bare word); a '#' inside
  // the quotes is part of the string, not a comment.
  void skip_string(std::string_view keyword) {
    const std::string what = "the string of " + std::string(keyword);
    const std::string_view token = cursor_.expect_token(what);
    if (token.front() == '"' && (token.size() < 2 || token.back() != '"')) {
      const std::size_t line = cursor_.line();
      if (cursor_.rest_of_line().find('"') == std::string_view::npos)
        cursor_.fail_at(line, "the string of " + std::string(keyword) + " has no closing '\"' on its line");
    }
    ++report_.skipped["medit " + std::string(keyword)];
  }

  void skip_section(const SkippedSection& section) {
    const std::string what = "the number of " + std::string(section.keyword);
    const std::size_t count = cursor_.read_count(what, min_entry_bytes(section.tokens_per_entry));
    const std::string entry_what = "an entry of " + std::string(section.keyword);  // built once, not per token
    for (std::size_t i = 0; i < count * section.tokens_per_entry; ++i) {
      const std::string_view token = cursor_.expect_token(entry_what);
      if (!looks_numeric(token))
        cursor_.fail(fmt::format("expected a number in {} (entry {} of {}), found '{}'", section.keyword,
                                 i / section.tokens_per_entry + 1, count, TextCursor::printable(token)));
    }
    if (count > 0) report_.skipped["medit " + std::string(section.keyword)] += count;
  }

  // A geometry-link section: its count, then entries of as many numbers as the first entry's line holds.
  void skip_geometry_links(std::string_view keyword) {
    const std::size_t count = cursor_.read_count("the number of " + std::string(keyword), min_entry_bytes(2));
    if (count == 0) return;
    std::size_t line = cursor_.line();
    std::string_view first = cursor_.rest_of_line();  // the first entry may follow the count on its line
    if (is_blank(first) && !cursor_.at_end()) {         // else it starts the next line that is not blank
      line = cursor_.line();
      first = cursor_.rest_of_line();
    }
    std::size_t size = 0;
    for (std::string_view rest = first; !is_blank(rest);) {
      rest.remove_prefix(std::min(rest.find_first_not_of(" \t"), rest.size()));
      const std::string_view token = rest.substr(0, rest.find_first_of(" \t"));
      if (token.empty() || token.front() == '#') break;
      if (!looks_numeric(token))
        cursor_.fail_at(line, fmt::format("expected a number in {} (entry 1 of {}), found '{}'", keyword, count,
                                          TextCursor::printable(token)));
      ++size;
      rest.remove_prefix(token.size());
    }
    if (size < 2 || size > 5)
      cursor_.fail_at(line, fmt::format("the first entry of {} has {} numbers; expected 2 to 5, one entry a line",
                                        keyword, size));
    cursor_.check_count_fits(count - 1, min_entry_bytes(size), "the number of " + std::string(keyword));
    for (std::size_t i = 0; i < (count - 1) * size; ++i) {
      const std::string_view token = cursor_.expect_token("an entry of " + std::string(keyword));
      if (!looks_numeric(token))
        cursor_.fail(fmt::format("expected a number in {} (entry {} of {}), found '{}'", keyword, i / size + 2, count,
                                 TextCursor::printable(token)));
    }
    report_.skipped["medit " + std::string(keyword)] += count;
  }

  static bool is_blank(std::string_view line) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    return first == std::string_view::npos || line[first] == '#';
  }

  TextCursor cursor_;
  HexMeshSource source_;
  ReadReport report_;
  bool dimension_seen_ = false;
  bool vertices_seen_ = false;
  std::size_t hexahedra_line_ = 0;
  std::size_t quadrilaterals_line_ = 0;
};

}  // namespace

ReadResult read_medit(std::string_view text, const std::string& source, const ReadOptions& options) {
  return MeditReader(text, source, options).read();
}

void write_medit(std::ostream& out, const HexMesh& mesh, const WriteOptions& options) {
  detail::write_medit_lists(out, detail::export_vertex_lists(mesh, "MEDIT .mesh"), options);
}

namespace detail {

void write_medit_lists(std::ostream& out, const HexMeshSource& lists, const WriteOptions& options) {
  const WriteProgress progress(options, lists.points.size() + lists.hexes.size());
  fmt::memory_buffer buffer;
  auto to = std::back_inserter(buffer);
  fmt::format_to(to, "MeshVersionFormatted 2\n\nDimension 3\n\nVertices\n{}\n", lists.points.size());
  for (std::size_t i = 0; i < lists.points.size(); ++i) {
    const Vec3& p = lists.points[i];
    fmt::format_to(to, "{} {} {} {}\n", p.x(), p.y(), p.z(), lists.point_labels[i]);
    flush_buffer(out, buffer, flush_threshold);
    progress.item(i);
  }
  fmt::format_to(to, "\nHexahedra\n{}\n", lists.hexes.size());
  for (std::size_t i = 0; i < lists.hexes.size(); ++i) {
    const auto& h = lists.hexes[i];
    fmt::format_to(to, "{} {} {} {} {} {} {} {} {}\n", h[0] + 1, h[1] + 1, h[2] + 1, h[3] + 1, h[4] + 1, h[5] + 1,
                   h[6] + 1, h[7] + 1, lists.hex_labels[i]);
    flush_buffer(out, buffer, flush_threshold);
    progress.item(lists.points.size() + i);
  }
  if (!lists.faces.empty()) {
    fmt::format_to(to, "\nQuadrilaterals\n{}\n", lists.faces.size());
    for (std::size_t i = 0; i < lists.faces.size(); ++i) {
      const auto& f = lists.faces[i];
      fmt::format_to(to, "{} {} {} {} {}\n", f[0] + 1, f[1] + 1, f[2] + 1, f[3] + 1, lists.face_labels[i]);
      flush_buffer(out, buffer, flush_threshold);
    }
  }
  fmt::format_to(to, "\nEnd\n");
  flush_buffer(out, buffer);
  progress.finish();
}

}  // namespace detail

}  // namespace hexdual
