// OpenVolumeMesh ASCII (.ovm): the lossless format, every entity and incidence stored explicitly.
//
//   OVM ASCII
//   Vertices N      then N lines "x y z"
//   Edges N         then N lines "from to"            (0-based vertex indices)
//   Faces N         then N lines "k he_0 .. he_k-1"   (halfedge 2e runs from->to, 2e+1 to->from)
//   Polyhedra N     then N lines "k hf_0 .. hf_k-1"   (halfface 2f has face f's orientation, 2f+1 the reverse)
//   then, in newer files, property blocks, which are skipped.
//
// Orientation: in the files OpenVolumeMesh writes (checked on every face of every cell of Cylinder.ovm),
// a cell lists its halffaces with right-hand-rule normals pointing INTO the cell. The reference hex lists
// its faces with outward normals, so a cell's outward cycle of a face is the reverse of its halfface.
// Only the halfface parities are used, never coordinates: a file with the opposite convention reads as
// mirrored hexes (negative volume), which the validator reports.
//
// The hex's corners and local face numbers come from the faces' shared edges. When the 6 halffaces are
// listed in local face order (as write_ovm lists them, and as OpenVolumeMesh's hexahedral meshes list
// opposite faces in pairs) that order is kept; otherwise the first halfface becomes the bottom (z-).
#include "hexdual/io/ovm.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <system_error>
#include <vector>

#include "hexdual/topology/hex_reference_element.h"

#include "text_cursor.h"

namespace hexdual {
namespace {

// ---- reading lines and fields --------------------------------------------------------------------------

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (lower(a[i]) != lower(b[i])) return false;
  return true;
}

std::string printable(std::string_view token) { return detail::TextCursor::printable(token); }

// The non-blank lines of a text, trimmed, with their 1-based numbers.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}

  std::optional<std::string_view> next() {
    while (pos_ < text_.size()) {
      const std::size_t newline = text_.find('\n', pos_);
      const std::size_t end = newline == std::string_view::npos ? text_.size() : newline;
      const std::string_view line = trimmed(text_.substr(pos_, end - pos_));
      pos_ = newline == std::string_view::npos ? text_.size() : newline + 1;
      ++number_;
      if (!line.empty() && line.front() != '#') return line;  // '#' starts a comment line, as in OpenVolumeMesh
    }
    number_ = physical_lines() + 1;  // errors at the end name the line after the last one
    return std::nullopt;
  }

  [[nodiscard]] std::size_t number() const { return number_; }
  [[nodiscard]] std::size_t remaining_bytes() const { return text_.size() - pos_; }
  [[nodiscard]] double fraction_read() const {
    return text_.empty() ? 1.0 : static_cast<double>(pos_) / static_cast<double>(text_.size());
  }

 private:
  [[nodiscard]] std::size_t physical_lines() const {
    std::size_t count = 0;
    for (char c : text_) count += c == '\n';
    return count + (!text_.empty() && text_.back() != '\n');
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

// The whitespace-separated fields of one line.
class Fields {
 public:
  explicit Fields(std::string_view line) : rest_(line) {}

  std::optional<std::string_view> next() {
    while (!rest_.empty() && is_blank(rest_.front())) rest_.remove_prefix(1);
    if (rest_.empty()) return std::nullopt;
    std::size_t end = 0;
    while (end < rest_.size() && !is_blank(rest_[end])) ++end;
    const std::string_view field = rest_.substr(0, end);
    rest_.remove_prefix(end);
    return field;
  }

  [[nodiscard]] bool done() const { return trimmed(rest_).empty(); }
  [[nodiscard]] std::string_view rest() const { return rest_; }

 private:
  std::string_view rest_;
};

std::string_view without_plus(std::string_view field) {
  if (field.size() > 1 && field.front() == '+') field.remove_prefix(1);
  return field;
}

std::optional<std::uint64_t> parse_index(std::string_view field) {
  field = without_plus(field);
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (error != std::errc() || end != field.data() + field.size()) return std::nullopt;
  return value;
}

std::optional<double> parse_coordinate(std::string_view field) {
  field = without_plus(field);
  double value = 0;
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (error != std::errc() || end != field.data() + field.size()) return std::nullopt;
  return value;
}

// ---- cells: corners and local faces from the shared edges ----------------------------------------------

// One face of a cell as seen from outside it: edges[i] joins cycle[i] and cycle[i+1].
struct OutwardFace {
  QuadHandle quad;
  std::array<VertexHandle, 4> cycle;
  std::array<EdgeHandle, 4> edges;
};

OutwardFace outward_face(const HexTopology& topology, std::uint64_t halfface) {
  const QuadHandle q(static_cast<std::uint32_t>(halfface / 2));
  const auto v = topology.quad_vertices(q);
  const auto e = topology.quad_edges(q);
  // The file's halfface points into the cell, so its reverse is outward: for an odd halfface (the reverse
  // of the face) that is the face's own cycle.
  if (halfface % 2 == 1) return {q, {v[0], v[1], v[2], v[3]}, {e[0], e[1], e[2], e[3]}};
  return {q, {v[0], v[3], v[2], v[1]}, {e[3], e[2], e[1], e[0]}};
}

int position_of(const OutwardFace& face, EdgeHandle e) {
  for (int i = 0; i < 4; ++i)
    if (face.edges[i] == e) return i;
  return -1;
}

struct DerivedHex {
  std::array<VertexHandle, 8> corners;
  std::array<QuadHandle, 6> quads;          // by local face
  std::array<int, 6> local_face_of_listed;  // for each listed halfface
};

struct Derivation {
  std::optional<DerivedHex> hex;
  std::string failure;
};

// The local face (z- being the bottom) of the side face on bottom edge i, which runs from b_i to b_i+1.
// With corners c0=b0, c1=b3, c2=b2, c3=b1 those edges are c0-c3 (x-), c3-c2 (y+), c2-c1 (x+), c1-c0 (y-).
constexpr std::array<int, 4> side_local_face{0, 3, 1, 2};

class HexFromFaces {
 public:
  HexFromFaces(const std::array<OutwardFace, 6>& faces, int bottom, int rotation)
      : faces_(faces), bottom_(bottom), rotation_(rotation) {}

  Derivation derive() {
    if (!find_sides() || !find_tops() || !check_top_face()) return {std::nullopt, failure_};
    const auto b = [&](int i) { return bottom_vertex(i); };
    DerivedHex hex;
    hex.corners = {b(0), b(3), b(2), b(1), top_[0], top_[3], top_[2], top_[1]};
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < i; ++j)
        if (hex.corners[i] == hex.corners[j])
          return {std::nullopt, fmt::format("corner vertex {} is repeated", hex.corners[i].index())};
    hex.quads[4] = faces_[bottom_].quad;
    hex.quads[5] = faces_[top_face_].quad;
    hex.local_face_of_listed[bottom_] = 4;
    hex.local_face_of_listed[top_face_] = 5;
    for (int i = 0; i < 4; ++i) {
      hex.quads[side_local_face[i]] = faces_[side_[i]].quad;
      hex.local_face_of_listed[side_[i]] = side_local_face[i];
    }
    return {hex, {}};
  }

 private:
  [[nodiscard]] VertexHandle bottom_vertex(int i) const { return faces_[bottom_].cycle[(rotation_ + i) % 4]; }
  [[nodiscard]] EdgeHandle bottom_edge(int i) const { return faces_[bottom_].edges[(rotation_ + i) % 4]; }
  [[nodiscard]] const OutwardFace& side(int i) const { return faces_[side_[i % 4]]; }
  [[nodiscard]] int at(int i, int offset) const { return (at_[i % 4] + offset) % 4; }

  bool fail(std::string message) {
    failure_ = std::move(message);
    return false;
  }

  // The face across each bottom edge, which must run that edge the other way round.
  bool find_sides() {
    for (int i = 0; i < 4; ++i) {
      int found = 0;
      for (int j = 0; j < 6; ++j) {
        if (j == bottom_) continue;
        const int k = position_of(faces_[j], bottom_edge(i));
        if (k < 0) continue;
        ++found;
        side_[i] = j;
        at_[i] = k;
      }
      if (found != 1)
        return fail(fmt::format("edge {} is on {} faces of the cell, not 2", bottom_edge(i).index(), found + 1));
      if (side(i).cycle[at(i, 0)] != bottom_vertex(i + 1))
        return fail(fmt::format("the halffaces on edge {} are not oriented consistently", bottom_edge(i).index()));
    }
    bool used[6] = {};
    used[bottom_] = true;
    for (int i = 0; i < 4; ++i) {
      if (used[side_[i]]) return fail("the faces of the cell do not form a cube");
      used[side_[i]] = true;
    }
    for (int j = 0; j < 6; ++j)
      if (!used[j]) top_face_ = j;
    return true;
  }

  // Side face i reads b_i+1, b_i, top_i, top_i+1; neighbouring sides must share the rising edge at b_i.
  bool find_tops() {
    for (int i = 0; i < 4; ++i) {
      const int previous = i + 3;
      const EdgeHandle rising = side(i).edges[at(i, 1)];
      if (side(previous).edges[at(previous, 3)] != rising)
        return fail(fmt::format("the side faces at vertex {} do not share an edge", bottom_vertex(i).index()));
      top_[i] = side(i).cycle[at(i, 2)];
    }
    return true;
  }

  // The last face must hold the 4 top edges of the sides, each run the other way round.
  bool check_top_face() {
    const OutwardFace& top = faces_[top_face_];
    for (int i = 0; i < 4; ++i) {
      const EdgeHandle edge = side(i).edges[at(i, 2)];
      const int m = position_of(top, edge);
      if (m < 0)
        return fail(
            fmt::format("face {} is not opposite face {} in a cube", top.quad.index(), faces_[bottom_].quad.index()));
      if (top.cycle[m] != top_[(i + 1) % 4])
        return fail(fmt::format("the halffaces on edge {} are not oriented consistently", edge.index()));
    }
    return true;
  }

  const std::array<OutwardFace, 6>& faces_;
  int bottom_;
  int rotation_;
  std::array<int, 4> side_{};
  std::array<int, 4> at_{};
  std::array<VertexHandle, 4> top_;
  int top_face_ = -1;
  std::string failure_;
};

bool in_listed_order(const DerivedHex& hex) {
  for (int j = 0; j < 6; ++j)
    if (hex.local_face_of_listed[j] != j) return false;
  return true;
}

Derivation derive_hex(const std::array<OutwardFace, 6>& faces) {
  for (int rotation = 0; rotation < 4; ++rotation) {
    Derivation d = HexFromFaces(faces, 4, rotation).derive();
    if (!d.hex) return d;  // not a cube: no other choice of bottom would make it one
    if (in_listed_order(*d.hex)) return d;
  }
  return HexFromFaces(faces, 0, 0).derive();
}

// ---- the reader ----------------------------------------------------------------------------------------

class OvmReader {
 public:
  OvmReader(std::string_view text, const std::string& source, const ReadOptions& options)
      : lines_(detail::without_byte_order_mark(text)), source_(source), options_(options) {}

  ReadResult read() {
    read_header();
    read_vertices();
    read_edges();
    read_faces();
    read_cells();
    read_properties();
    if (options_.progress) options_.progress(1.0);
    result_.report.format = "ovm";
    // Every vertex and polyhedron of the file is the entity of the same position: handles are its numbers.
    result_.report.vertex_numbers = {"vertex", 0, {}, result_.mesh.topology().vertex_capacity()};
    result_.report.hex_numbers = {"polyhedron", 0, {}, result_.mesh.topology().hex_capacity()};
    return std::move(result_);
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { throw ParseError(source_, lines_.number(), message); }

  HexMesh& mesh() { return result_.mesh; }
  const HexTopology& topology() const { return result_.mesh.topology(); }

  std::string_view expect_line(std::string_view what) {
    const auto line = lines_.next();
    if (!line) fail(fmt::format("unexpected end of file, expected {}", what));
    return *line;
  }

  void report_progress() const {
    if (options_.progress) options_.progress(lines_.fraction_read());
  }

  void read_header() {
    const std::string_view line = expect_line("'OVM ASCII'");
    Fields fields(line);
    const auto magic = fields.next();
    const auto kind = fields.next();
    if (magic && iequals(*magic, "ovm") && kind && iequals(*kind, "binary"))
      fail("binary .ovm files are not supported; write them as OVM ASCII");
    if (!magic || !iequals(*magic, "ovm") || !kind || !iequals(*kind, "ascii") || !fields.done())
      fail(fmt::format("expected 'OVM ASCII', found '{}'", printable(line)));
  }

  // "Keyword N" on one line, or the keyword and then N on the next.
  std::uint32_t read_section_count(std::string_view keyword) {
    const std::string_view line = expect_line(fmt::format("'{}'", keyword));
    Fields fields(line);
    const auto word = fields.next();
    if (!word || !iequals(*word, keyword)) fail(fmt::format("expected '{}', found '{}'", keyword, printable(line)));
    std::optional<std::string_view> count_field = fields.next();
    if (!count_field) {
      Fields next_line(expect_line(fmt::format("the number of {}", keyword)));
      count_field = next_line.next();
      if (!next_line.done()) fail(fmt::format("expected the number of {} alone on its line", keyword));
    } else if (!fields.done()) {
      fail(fmt::format("expected the number of {} alone after '{}'", keyword, keyword));
    }
    const auto count = parse_index(*count_field);
    if (!count) fail(fmt::format("expected the number of {}, found '{}'", keyword, printable(*count_field)));
    if (*count >= VertexHandle::invalid_index)
      fail(fmt::format("{} {} is more than the mesh can hold", keyword, *count));
    // Every entry takes a line of at least 2 bytes; a larger count is a truncated or corrupt file.
    if (*count > lines_.remaining_bytes() / 2)
      fail(fmt::format("{} {} is more than the rest of the file can hold", keyword, *count));
    return static_cast<std::uint32_t>(*count);
  }

  // Storage for `count` entries, but no more than the rest of the text can hold at `min_bytes_each`
  // bytes per valid entry, so that a corrupt count cannot make us allocate.
  [[nodiscard]] std::size_t backed(std::uint32_t count, std::size_t min_bytes_each) const {
    return std::min<std::size_t>(count, lines_.remaining_bytes() / min_bytes_each + 1);
  }

  std::uint64_t read_index(Fields& fields, std::string_view what, std::uint64_t limit) {
    const auto field = fields.next();
    if (!field) fail(fmt::format("expected {}", what));
    const auto index = parse_index(*field);
    if (!index) fail(fmt::format("expected {} (a non-negative integer), found '{}'", what, printable(*field)));
    if (*index >= limit) fail(fmt::format("{} {} is out of range (there are {})", what, *index, limit));
    return *index;
  }

  void expect_end_of_entry(const Fields& fields, std::string_view entry) {
    if (!fields.done()) fail(fmt::format("unexpected text after the {}", entry));
  }

  void read_vertices() {
    const std::uint32_t count = read_section_count("Vertices");
    mesh().reserve(backed(count, 6), 0, 0, 0);
    for (std::uint32_t i = 0; i < count; ++i) {
      Fields fields(expect_line(fmt::format("vertex {} of {}", i, count)));
      Vec3 p;
      for (int axis = 0; axis < 3; ++axis) {
        const auto field = fields.next();
        if (!field) fail(fmt::format("vertex {} has fewer than 3 coordinates", i));
        const auto value = parse_coordinate(*field);
        if (!value) fail(fmt::format("vertex {}: expected a number, found '{}'", i, printable(*field)));
        if (!std::isfinite(*value)) fail(fmt::format("vertex {}: coordinate '{}' is not finite", i, printable(*field)));
        p[axis] = *value;
      }
      expect_end_of_entry(fields, fmt::format("3 coordinates of vertex {}", i));
      mesh().add_vertex(p);
    }
    report_progress();
  }

  void read_edges() {
    const std::uint32_t count = read_section_count("Edges");
    const std::uint64_t vertices = topology().vertex_capacity();
    mesh().reserve(0, backed(count, 4), 0, 0);
    for (std::uint32_t i = 0; i < count; ++i) {
      Fields fields(expect_line(fmt::format("edge {} of {}", i, count)));
      const auto a = read_index(fields, fmt::format("edge {}: vertex", i), vertices);
      const auto b = read_index(fields, fmt::format("edge {}: vertex", i), vertices);
      expect_end_of_entry(fields, fmt::format("2 vertices of edge {}", i));
      if (a == b) fail(fmt::format("edge {} joins vertex {} to itself", i, a));
      mesh().add_edge(VertexHandle(static_cast<std::uint32_t>(a)), VertexHandle(static_cast<std::uint32_t>(b)));
    }
    report_progress();
  }

  std::array<VertexHandle, 2> halfedge_ends(std::uint64_t halfedge) const {
    const auto ends = topology().edge_vertices(EdgeHandle(static_cast<std::uint32_t>(halfedge / 2)));
    if (halfedge % 2 == 0) return ends;
    return {ends[1], ends[0]};
  }

  void read_faces() {
    const std::uint32_t count = read_section_count("Faces");
    const std::uint64_t halfedges = 2 * std::uint64_t{topology().edge_capacity()};
    mesh().reserve(0, 0, backed(count, 10), 0);
    for (std::uint32_t i = 0; i < count; ++i) {
      Fields fields(expect_line(fmt::format("face {} of {}", i, count)));
      const auto size = read_index(fields, fmt::format("face {}: number of halfedges", i), ~std::uint64_t{0});
      if (size != 4) fail(fmt::format("face {} has {} halfedges; only quads are supported", i, size));
      std::array<std::uint64_t, 4> he;
      for (auto& h : he) h = read_index(fields, fmt::format("face {}: halfedge", i), halfedges);
      expect_end_of_entry(fields, fmt::format("4 halfedges of face {}", i));
      add_quad(i, he);
    }
    report_progress();
  }

  void add_quad(std::uint32_t face, const std::array<std::uint64_t, 4>& he) {
    std::array<VertexHandle, 4> vertices;
    std::array<EdgeHandle, 4> edges;
    for (int k = 0; k < 4; ++k) {
      const auto ends = halfedge_ends(he[k]);
      const auto next_ends = halfedge_ends(he[(k + 1) % 4]);
      if (ends[1] != next_ends[0])
        fail(fmt::format("face {}: halfedge {} ends at vertex {} but halfedge {} starts at vertex {}", face, he[k],
                         ends[1].index(), he[(k + 1) % 4], next_ends[0].index()));
      vertices[k] = ends[0];
      edges[k] = EdgeHandle(static_cast<std::uint32_t>(he[k] / 2));
    }
    for (int k = 0; k < 4; ++k)
      for (int j = 0; j < k; ++j)
        if (vertices[k] == vertices[j]) fail(fmt::format("face {} passes vertex {} twice", face, vertices[k].index()));
    mesh().add_quad(vertices, edges);
  }

  void read_cells() {
    const std::uint32_t count = read_section_count("Polyhedra");
    const std::uint64_t halffaces = 2 * std::uint64_t{topology().quad_capacity()};
    mesh().reserve(0, 0, 0, backed(count, 14));
    for (std::uint32_t i = 0; i < count; ++i) {
      Fields fields(expect_line(fmt::format("polyhedron {} of {}", i, count)));
      const auto size = read_index(fields, fmt::format("polyhedron {}: number of halffaces", i), ~std::uint64_t{0});
      if (size != 6) fail(fmt::format("polyhedron {} has {} faces; only hexahedra are supported", i, size));
      std::array<std::uint64_t, 6> hf;
      for (auto& h : hf) h = read_index(fields, fmt::format("polyhedron {}: halfface", i), halffaces);
      expect_end_of_entry(fields, fmt::format("6 halffaces of polyhedron {}", i));
      add_hex(i, hf);
    }
    report_progress();
  }

  void check_face_is_free(std::uint32_t cell, QuadHandle q) {
    if (topology().num_quad_hexes(q) < 2) return;
    const auto hexes = topology().quad_hexes(q);
    fail(fmt::format("face {} is on polyhedra {}, {} and {}; a face can be on at most 2", q.index(), hexes[0].index(),
                     hexes[1].index(), cell));
  }

  void add_hex(std::uint32_t cell, const std::array<std::uint64_t, 6>& hf) {
    std::array<OutwardFace, 6> faces;
    for (int j = 0; j < 6; ++j) {
      for (int k = 0; k < j; ++k)
        if (hf[j] / 2 == hf[k] / 2) fail(fmt::format("polyhedron {} has face {} twice", cell, hf[j] / 2));
      faces[j] = outward_face(topology(), hf[j]);
      check_face_is_free(cell, faces[j].quad);
    }
    const Derivation d = derive_hex(faces);
    if (!d.hex) fail(fmt::format("polyhedron {} is not a hexahedron: {}", cell, d.failure));
    try {
      mesh().add_hex(d.hex->corners, d.hex->quads);
    } catch (const TopologyError& e) {
      fail(fmt::format("polyhedron {}: {}", cell, e.what()));
    }
  }

  // Property blocks follow the topology. OpenVolumeMesh writes each as a line `VProp int "name"` (VProp,
  // EProp, HEProp, FProp, HFProp, CProp or MProp; it reads them in any case) and then one line per entity
  // of that kind; VProp, FProp and CProp int "label" hold the vertex, quad and hex labels (what the writer
  // below writes). Older files have blocks
  // headed "Vertex_Property", "Cell_Property", ...: reported and read past.
  void read_properties() {
    while (const auto line = lines_.next()) {
      Fields fields(*line);
      const std::string_view word = *fields.next();
      if (const auto entities = property_entities(word)) {
        read_property(word, fields, *entities);
        continue;
      }
      constexpr std::string_view suffix = "_property";
      if (word.size() > suffix.size() && iequals(word.substr(word.size() - suffix.size()), suffix))
        ++result_.report.skipped[fmt::format("ovm {}", printable(word))];
    }
  }

  // How many values a property of this kind has, or nullopt when `word` names no kind.
  [[nodiscard]] std::optional<std::size_t> property_entities(std::string_view word) const {
    const HexTopology& t = topology();
    if (iequals(word, "VProp")) return t.num_vertices();
    if (iequals(word, "EProp")) return t.num_edges();
    if (iequals(word, "HEProp")) return 2 * t.num_edges();
    if (iequals(word, "FProp")) return t.num_quads();
    if (iequals(word, "HFProp")) return 2 * t.num_quads();
    if (iequals(word, "CProp")) return t.num_hexes();
    if (iequals(word, "MProp")) return 1;
    return std::nullopt;
  }

  void read_property(std::string_view kind, Fields& fields, std::size_t values) {
    const auto type = fields.next();
    if (!type) fail(fmt::format("{} without a type", kind));
    const std::string_view rest = trimmed(fields.rest());
    if (rest.size() < 2 || rest.front() != '"' || rest.back() != '"')
      fail(fmt::format("{} {}: expected a quoted name, found '{}'", kind, printable(*type), printable(rest)));
    const std::string_view name = rest.substr(1, rest.size() - 2);
    const bool labels = *type == "int" && name == "label" &&
                        (iequals(kind, "VProp") || iequals(kind, "FProp") || iequals(kind, "CProp"));
    std::vector<int> read;
    for (std::size_t i = 0; i < values; ++i) {
      const std::string_view line = expect_line(fmt::format("value {} of {} of {} \"{}\"", i, values, kind, printable(name)));
      if (!labels) continue;
      int label = 0;
      const auto [end, error] = std::from_chars(line.data(), line.data() + line.size(), label);
      if (error != std::errc() || end != line.data() + line.size())
        fail(fmt::format("{} int \"label\": value {} is not an int: '{}'", kind, i, printable(line)));
      read.push_back(label);
    }
    if (!labels) {
      ++result_.report.skipped[fmt::format("ovm {} {} \"{}\"", kind, printable(*type), printable(name))];
      return;
    }
    for (std::uint32_t i = 0; i < read.size(); ++i) {
      if (iequals(kind, "VProp")) mesh().set_vertex_label(VertexHandle(i), read[i]);
      else if (iequals(kind, "FProp")) mesh().set_quad_label(QuadHandle(i), read[i]);
      else mesh().set_hex_label(HexHandle(i), read[i]);
    }
  }

  Lines lines_;
  const std::string& source_;
  const ReadOptions& options_;
  ReadResult result_;
};

// ---- the writer ----------------------------------------------------------------------------------------

// Dense 0-based file indices of the live entities, in handle order.
struct DenseNumbering {
  std::vector<std::uint32_t> vertices, edges, quads;
};

template <class Range>
std::vector<std::uint32_t> number_densely(Range live, std::uint32_t capacity) {
  std::vector<std::uint32_t> index(capacity, 0);
  std::uint32_t next = 0;
  for (auto h : live) index[h.index()] = next++;
  return index;
}

DenseNumbering number_live_entities(const HexTopology& t) {
  return {number_densely(t.vertices(), t.vertex_capacity()), number_densely(t.edges(), t.edge_capacity()),
          number_densely(t.quads(), t.quad_capacity())};
}

std::uint64_t halfedge_of_side(const HexTopology& t, const DenseNumbering& n, QuadHandle q, int side) {
  const EdgeHandle e = t.quad_edges(q)[side];
  const bool forward = t.edge_vertices(e)[0] == t.quad_vertices(q)[side];
  return 2 * std::uint64_t{n.edges[e.index()]} + (forward ? 0 : 1);
}

// The halfface of local face f that points into the hex (see the orientation note at the top).
std::uint64_t halfface_of_face(const HexTopology& t, const DenseNumbering& n, HexHandle h, int f) {
  const QuadHandle q = t.hex_quads(h)[f];
  const auto corners = t.hex_vertices(h);
  const VertexHandle first = corners[reference_hex::face_corners[f][0]];
  const VertexHandle second = corners[reference_hex::face_corners[f][1]];
  const auto cycle = t.quad_vertices(q);
  bool quad_runs_outward = false;
  for (int k = 0; k < 4; ++k)
    if (cycle[k] == first && cycle[(k + 1) % 4] == second) quad_runs_outward = true;
  return 2 * std::uint64_t{n.quads[q.index()]} + (quad_runs_outward ? 1 : 0);
}

class OvmWriter {
 public:
  OvmWriter(std::ostream& out, const HexMesh& mesh, const WriteOptions& options)
      : out_(out), mesh_(mesh), t_(mesh.topology()), options_(options), n_(number_live_entities(t_)) {}

  void write() {
    fmt::format_to(std::back_inserter(buffer_), "OVM ASCII\n");
    write_vertices();
    write_edges();
    write_faces();
    write_cells();
    write_labels();
    flush(1.0);
  }

 private:
  void flush(double fraction) {
    out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    buffer_.clear();
    if (options_.progress) options_.progress(fraction);
  }

  void write_vertices() {
    fmt::format_to(std::back_inserter(buffer_), "Vertices\n{}\n", t_.num_vertices());
    for (VertexHandle v : t_.vertices()) {
      const Vec3& p = mesh_.position(v);
      fmt::format_to(std::back_inserter(buffer_), "{} {} {}\n", p.x(), p.y(), p.z());
    }
    flush(0.25);
  }

  void write_edges() {
    fmt::format_to(std::back_inserter(buffer_), "Edges\n{}\n", t_.num_edges());
    for (EdgeHandle e : t_.edges()) {
      const auto ends = t_.edge_vertices(e);
      fmt::format_to(std::back_inserter(buffer_), "{} {}\n", n_.vertices[ends[0].index()],
                     n_.vertices[ends[1].index()]);
    }
    flush(0.5);
  }

  void write_faces() {
    fmt::format_to(std::back_inserter(buffer_), "Faces\n{}\n", t_.num_quads());
    for (QuadHandle q : t_.quads())
      fmt::format_to(std::back_inserter(buffer_), "4 {} {} {} {}\n", halfedge_of_side(t_, n_, q, 0),
                     halfedge_of_side(t_, n_, q, 1), halfedge_of_side(t_, n_, q, 2), halfedge_of_side(t_, n_, q, 3));
    flush(0.75);
  }

  void write_cells() {
    fmt::format_to(std::back_inserter(buffer_), "Polyhedra\n{}\n", t_.num_hexes());
    for (HexHandle h : t_.hexes()) {
      fmt::format_to(std::back_inserter(buffer_), "6");
      for (int f = 0; f < 6; ++f) fmt::format_to(std::back_inserter(buffer_), " {}", halfface_of_face(t_, n_, h, f));
      buffer_.push_back('\n');
    }
  }

  // Vertex, quad and hex labels as OpenVolumeMesh properties, `VProp int "label"`, `FProp int "label"` and
  // `CProp int "label"`, each written only when some label is not 0. Faces are explicit here, so a label on
  // any quad (interior ones, and each of two quads on the same vertices) survives.
  void write_labels() {
    const bool vertex_labels = std::any_of(t_.vertices().begin(), t_.vertices().end(),
                                           [&](VertexHandle v) { return mesh_.vertex_label(v) != 0; });
    if (vertex_labels) {
      fmt::format_to(std::back_inserter(buffer_), "VProp int \"label\"\n");
      for (VertexHandle v : t_.vertices()) fmt::format_to(std::back_inserter(buffer_), "{}\n", mesh_.vertex_label(v));
    }
    const bool quad_labels = mesh_.has_quad_labels() && std::any_of(t_.quads().begin(), t_.quads().end(), [&](QuadHandle q) {
      return mesh_.quad_label(q) != 0;
    });
    if (quad_labels) {
      fmt::format_to(std::back_inserter(buffer_), "FProp int \"label\"\n");
      for (QuadHandle q : t_.quads()) fmt::format_to(std::back_inserter(buffer_), "{}\n", mesh_.quad_label(q));
    }
    const bool hex_labels = std::any_of(t_.hexes().begin(), t_.hexes().end(),
                                        [&](HexHandle h) { return mesh_.hex_label(h) != 0; });
    if (hex_labels) {
      fmt::format_to(std::back_inserter(buffer_), "CProp int \"label\"\n");
      for (HexHandle h : t_.hexes()) fmt::format_to(std::back_inserter(buffer_), "{}\n", mesh_.hex_label(h));
    }
  }

  std::ostream& out_;
  const HexMesh& mesh_;
  const HexTopology& t_;
  const WriteOptions& options_;
  DenseNumbering n_;
  fmt::memory_buffer buffer_;
};

}  // namespace

ReadResult read_ovm(std::string_view text, const std::string& source, const ReadOptions& options) {
  return OvmReader(text, source, options).read();
}

void write_ovm(std::ostream& out, const HexMesh& mesh, const WriteOptions& options) {
  OvmWriter(out, mesh, options).write();
}

}  // namespace hexdual
