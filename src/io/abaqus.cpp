#include "hexdual/io/abaqus.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <list>
#include <map>
#include <numbers>
#include <numeric>
#include <optional>
#include <ostream>
#include <unordered_map>
#include <utility>

#include "hexdual/topology/huge_pages.h"
#include "tag_map.h"
#include "text_cursor.h"
#include "vertex_lists.h"

namespace hexdual {

namespace {

using detail::TagMap;

// Brick side S1..S6 as positions in the element's node list (Abaqus's face numbering of C3D8). Each lists
// its corners with the normal pointing into the element.
constexpr std::array<std::array<int, 4>, 6> brick_sides{{
    {0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1}, {1, 5, 6, 2}, {2, 6, 7, 3}, {3, 7, 4, 0}}};

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return out;
}

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

std::string printable(std::string_view token) { return detail::TextCursor::printable(token); }

// Whether `type` is one of `families`: a family's name, then nothing or a letter and more letters and digits
// (C3D8 gives C3D8, C3D8R, C3D8RH, not C3D81).
bool in_family(std::string_view type, std::initializer_list<std::string_view> families) {
  for (std::string_view family : families) {
    if (!type.starts_with(family)) continue;
    const std::string_view rest = type.substr(family.size());
    const auto letter = [](char c) { return c >= 'A' && c <= 'Z'; };
    return rest.empty() || (letter(rest.front()) && std::all_of(rest.begin(), rest.end(), [&](char c) {
                              return letter(c) || (c >= '0' && c <= '9');
                            }));
  }
  return false;
}

// An 8-node brick: C3D8 with its letters (R, I, H, T, P...), the heat-transfer and acoustic DC3D8 and
// AC3D8, and the continuum shells SC8R and SC8RT.
bool is_brick(std::string_view type) { return in_family(type, {"DC3D8", "AC3D8", "C3D8", "SC8"}); }

// A 4-node element type, a quad: shells S4 and S4R..., membranes M3D4, surface elements SFM3D4, rigid
// R3D4, plane CPS4, CPE4, CAX4 and the heat-transfer DS4, DC2D4. Their element sets label faces.
bool is_quad(std::string_view type) {
  return in_family(type, {"SFM3D4", "M3D4", "R3D4", "DC2D4", "CPS4", "CPE4", "CAX4", "DS4", "S4"});
}

enum class ElementKind { brick, quad, other };

// Nodes of a solid element type C3D<n>... (the only elements with more than 15 nodes, so the only ones whose
// data continues on further lines); nullopt for other types.
std::optional<std::size_t> solid_nodes(std::string_view type) {
  for (std::string_view prefix : {"DC3D", "AC3D", "C3D"}) {
    if (!type.starts_with(prefix)) continue;
    std::size_t n = 0;
    const char* first = type.data() + prefix.size();
    const auto [end, error] = std::from_chars(first, type.data() + type.size(), n);
    if (error == std::errc() && end != first && n <= 27) return n;  // C3D27 has the most nodes
    return std::nullopt;
  }
  return std::nullopt;
}

// A keyword line: "*Element, type=C3D8R, elset=Steel".
struct Keyword {
  std::string name;  // upper case without blanks: "ELEMENT", "ENDPART"
  std::vector<std::pair<std::string, std::string>> parameters;  // key in upper case, value as written
  std::size_t line = 0;

  [[nodiscard]] const std::string* find(std::string_view key) const {
    for (const auto& [k, v] : parameters)
      if (k == key) return &v;
    return nullptr;
  }
};

Keyword parse_keyword(std::string_view text, std::size_t line) {
  Keyword keyword;
  keyword.line = line;
  std::size_t start = 1;  // after '*'
  bool first = true;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string_view field = trim(text.substr(start, comma - start));
    if (first) {
      for (char c : upper(field))
        if (c != ' ' && c != '\t') keyword.name += c;
      first = false;
    } else if (!field.empty()) {
      const std::size_t equals = field.find('=');
      std::string key;
      for (char c : upper(trim(field.substr(0, equals))))
        if (c != ' ' && c != '\t') key += c;
      std::string_view value = equals == std::string_view::npos ? std::string_view() : trim(field.substr(equals + 1));
      if (value.size() >= 2 && value.front() == '"' && value.back() == '"') value = value.substr(1, value.size() - 2);
      keyword.parameters.emplace_back(std::move(key), std::string(value));
    }
    start = comma + 1;
  }
  return keyword;
}

// A named set or surface as the file gives it: its members (numbers, or earlier sets' names resolved).
struct NamedSet {
  std::string name;          // as written
  std::size_t line = 0;      // where it was first defined
  bool gives_labels = true;  // not INTERNAL, and in the mesh's own numbering
  std::vector<std::uint64_t> members;  // node or element numbers
};

// One line of an element-based surface: an element (or every element of a set) and a side.
struct SurfaceEntry {
  std::vector<std::uint64_t> elements;
  int side = 0;  // 0..5 for S1..S6
  std::size_t line = 0;
};

struct Surface {
  std::string name;
  std::size_t line = 0;
  bool gives_labels = true;
  std::vector<SurfaceEntry> entries;
};

// The sets of one kind by upper-case name, in the order they were first defined.
template <class Set>
class SetTable {
 public:
  Set& define(const std::string& name, std::size_t line, bool& fresh) {
    const std::string key = upper(name);
    const auto [it, inserted] = index_.try_emplace(key, sets_.size());
    fresh = inserted;
    if (inserted) {
      sets_.emplace_back();
      sets_.back().name = name;
      sets_.back().line = line;
    }
    return sets_[it->second];
  }
  /// The set named `name` (an instance's "Part-1-1.Set-1" is looked up as "Set-1"), or nullptr.
  [[nodiscard]] const Set* find(std::string_view name) const {
    const std::size_t dot = name.rfind('.');
    if (dot != std::string_view::npos) name = name.substr(dot + 1);
    const auto it = index_.find(upper(name));
    return it == index_.end() ? nullptr : &sets_[it->second];
  }
  [[nodiscard]] const std::vector<Set>& sets() const { return sets_; }

 private:
  std::unordered_map<std::string, std::size_t> index_;
  std::vector<Set> sets_;
};

// Where in an Abaqus/CAE file the reader is.
enum class Scope { model, part, assembly, instance };

class AbaqusReader {
 public:
  AbaqusReader(std::string_view text, const std::string& source, const ReadOptions& options)
      : text_(text), options_(options), progress_step_(std::max<std::size_t>(text.size() / 100, 1)) {
    open_.push_back({text, 0});
    sources_.push_back(source);
  }

  ReadResult read() {
    reserve_for_lines(static_cast<std::size_t>(std::count(text_.begin(), text_.end(), '\n')) + 1);
    std::optional<Keyword> keyword = next_keyword_or_data_error();
    while (keyword) keyword = read_keyword(*keyword);
    if (nodes_.empty() && element_numbers_.empty()) fail(0, "no *NODE or *ELEMENT data: not an Abaqus input file with a mesh");
    if (options_.progress) options_.progress(1.0);
    return finish();
  }

 private:
  // ---- lines ----------------------------------------------------------------------------------------------

  // Room for a node or element a line: a million-hex file would otherwise copy its arrays as they grow.
  // Only what is filled is touched (the rest is address space).
  void reserve_for_lines(std::size_t lines) {
    reserve_with_huge_pages(nodes_, lines);
    reserve_with_huge_pages(node_lines_, lines);
    reserve_with_huge_pages(points_, lines);
    reserve_with_huge_pages(element_numbers_, lines);
    reserve_with_huge_pages(element_lines_, lines);
    reserve_with_huge_pages(element_hex_, lines);
    reserve_with_huge_pages(element_quad_, lines);
    reserve_with_huge_pages(hex_nodes_, lines);
    reserve_with_huge_pages(hex_numbers_, lines);
    reserve_with_huge_pages(hex_lines_, lines);
  }

  // A place in the input is a line number, and above bit 40 the file: 0 for the one read, then the files
  // *INCLUDE brings in, in the order they were opened.
  static constexpr int file_shift = 40;
  [[nodiscard]] static std::size_t line_of(std::size_t place) { return place & ((std::size_t{1} << file_shift) - 1); }
  [[nodiscard]] static std::size_t file_of(std::size_t place) { return place >> file_shift; }

  [[noreturn]] void fail(std::size_t place, const std::string& message) const {
    throw ParseError(sources_[file_of(place)], line_of(place), message);
  }
  // "line 12", or "line 12 of mesh.inp" in an included file.
  [[nodiscard]] std::string where(std::size_t place) const {
    if (file_of(place) == 0) return fmt::format("line {}", line_of(place));
    return fmt::format("line {} of {}", line_of(place), sources_[file_of(place)]);
  }

  // The next line that is not blank and not a comment, and its place; nullopt at the end. An *INCLUDE line
  // is replaced by the lines of the file it names.
  std::optional<std::pair<std::string_view, std::size_t>> next_line() {
    while (true) {
      OpenText& t = open_.back();
      if (t.pos >= t.text.size()) {
        if (open_.size() == 1) return std::nullopt;
        open_.pop_back();
        continue;
      }
      const std::size_t newline = std::min(t.text.find('\n', t.pos), t.text.size());
      const std::string_view line = trim(t.text.substr(t.pos, newline - t.pos));
      t.pos = newline + 1;
      ++t.line;
      if (open_.size() == 1 && options_.progress && t.pos >= reported_ + progress_step_) {
        reported_ = t.pos;
        options_.progress(static_cast<double>(std::min(t.pos, t.text.size())) / static_cast<double>(t.text.size()));
      }
      if (line.empty() || line.starts_with("**")) continue;
      const std::size_t place = (t.file << file_shift) | t.line;
      if (line.front() == '*' && line.size() > 1 && (line[1] == 'I' || line[1] == 'i')) {
        const Keyword keyword = parse_keyword(line, place);
        if (keyword.name == "INCLUDE") {
          open_input(keyword);
          continue;
        }
      }
      return std::pair{line, place};
    }
  }

  // Reads on in the file an INPUT= parameter names (*INCLUDE's, or the data of *NODE, *ELEMENT...).
  void open_input(const Keyword& k) {
    const std::string* input = k.find("INPUT");
    if (input == nullptr || input->empty()) fail(k.line, fmt::format("*{} without INPUT=", k.name));
    if (!options_.open_included)
      fail(k.line, fmt::format("*{}, INPUT={}: the file is not followed here; read this file from disk (hexdual's "
                               "commands do), or put the text of that one in it", k.name, printable(*input)));
    if (open_.size() > 16) fail(k.line, "*INCLUDE nested more than 16 deep: does a file include itself?");
    try {
      included_.push_back(options_.open_included(*input));
    } catch (const std::exception& error) {
      fail(k.line, fmt::format("*{}, INPUT={}: {}", k.name, printable(*input), error.what()));
    }
    sources_.push_back(*input);
    total_bytes_ += included_.back().size();
    entries_left_ += 8 * std::uint64_t{included_.back().size()};
    open_.push_back({included_.back(), sources_.size() - 1});
  }

  // The data lines after a keyword, each passed to `take(line, at)`, up to the next keyword.
  template <class Take>
  std::optional<Keyword> read_data(Take take) {
    while (auto line = next_line()) {
      if (line->first.front() == '*') return parse_keyword(line->first, line->second);
      take(line->first, line->second);
    }
    return std::nullopt;
  }

  std::optional<Keyword> skip_data() {
    return read_data([](std::string_view, std::size_t) {});
  }

  std::optional<Keyword> next_keyword_or_data_error() {
    const auto line = next_line();
    if (!line) return std::nullopt;
    if (line->first.front() != '*') fail(line->second, "data before any keyword: not an Abaqus input file");
    return parse_keyword(line->first, line->second);
  }

  // The comma-separated fields of a line, trimmed; a trailing empty field (a line ending in ',') is dropped.
  const std::vector<std::string_view>& fields(std::string_view line) {
    fields_.clear();
    std::size_t start = 0;
    while (start <= line.size()) {
      const std::size_t comma = std::min(line.find(',', start), line.size());
      fields_.push_back(trim(line.substr(start, comma - start)));
      start = comma + 1;
    }
    if (fields_.size() > 1 && fields_.back().empty()) fields_.pop_back();
    return fields_;
  }

  std::uint64_t positive_integer(std::string_view field, std::size_t line, const char* what) const {
    std::uint64_t value = 0;
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (error != std::errc() || end != field.data() + field.size() || value == 0)
      fail(line, fmt::format("'{}' is no {} (a positive integer)", printable(field), what));
    return value;
  }

  double coordinate(std::string_view field, std::size_t line) const {
    if (field.empty()) return 0.0;  // Abaqus reads an empty field as 0
    if (field.front() == '+') field.remove_prefix(1);
    double value = 0;
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (error != std::errc() || end != field.data() + field.size())
      fail(line, fmt::format("'{}' is not a coordinate", printable(field)));
    if (!std::isfinite(value)) fail(line, fmt::format("coordinate '{}' is not finite", printable(field)));
    return value;
  }

  // Sets that name other sets copy their members; so that a few lines naming each other cannot fill the
  // memory, the copies and generated ranges together may hold at most 8 entries per byte of the file.
  void spend(std::uint64_t entries, std::size_t line) {
    if (entries > entries_left_)
      fail(line, "the sets name each other or generate ranges into more entries than a file of this size can mean");
    entries_left_ -= entries;
  }

  // ---- keywords ---------------------------------------------------------------------------------------------

  std::optional<Keyword> read_keyword(const Keyword& k) {
    // The data of these can be in another file.
    if (k.find("INPUT") != nullptr && (k.name == "NODE" || k.name == "ELEMENT" || k.name == "NSET" || k.name == "ELSET"))
      open_input(k);
    if (k.name == "NODE") return read_nodes(k);
    if (k.name == "ELEMENT") return read_elements(k);
    if (k.name == "NSET") return read_set(k, node_sets_, "node set");
    if (k.name == "ELSET") return read_set(k, element_sets_, "element set");
    if (k.name == "SURFACE") return read_surface(k);
    if (k.name == "PART") return enter_part(k);
    if (k.name == "INSTANCE") return read_instance(k);
    if (k.name == "ENDPART" || k.name == "ENDASSEMBLY") {
      scope_ = Scope::model;
      return skip_data();
    }
    if (k.name == "ASSEMBLY" || k.name == "ENDINSTANCE") {
      scope_ = Scope::assembly;
      return skip_data();
    }
    if (k.name != "HEADING") ++report_.skipped["abaqus keywords without mesh data"];
    return skip_data();
  }

  // Nodes and elements belong to the mesh at model level or in the part; at assembly level they are
  // reference points and the like.
  [[nodiscard]] bool in_mesh_numbering() const { return scope_ == Scope::model || scope_ == Scope::part; }

  std::optional<Keyword> enter_part(const Keyword& k) {
    const std::string* name = k.find("NAME");
    const std::string part = name ? *name : std::string();
    if (part_.has_value())
      fail(k.line, fmt::format("a second part '{}' (the first, '{}', is on {}): hexdual reads files with one part",
                               printable(part), printable(part_->first), where(part_->second)));
    part_ = std::pair{part, k.line};
    scope_ = Scope::part;
    return skip_data();
  }

  std::optional<Keyword> read_instance(const Keyword& k) {
    const std::string* name = k.find("NAME");
    const std::string* part = k.find("PART");
    if (instance_line_ != 0)
      fail(k.line, fmt::format("a second instance '{}' (the first is on {}): hexdual reads files with one instance "
                               "of one part", printable(name ? *name : ""), where(instance_line_)));
    if (part == nullptr) fail(k.line, "*INSTANCE without PART=: an instance of what?");
    if (!part_ || upper(*part) != upper(part_->first))
      fail(k.line, fmt::format("*INSTANCE of part '{}', which is not the part defined before it", printable(*part)));
    instance_line_ = k.line;
    scope_ = Scope::instance;
    int placement_line = 0;
    return read_data([&](std::string_view line, std::size_t at) {
      const auto& f = fields(line);
      std::vector<double> values;
      for (std::string_view field : f) values.push_back(coordinate(field, at));
      if (placement_line == 0 && values.size() >= 3) {
        translation_ = Vec3(values[0], values[1], values[2]);
      } else if (placement_line == 1 && values.size() >= 7) {
        const Vec3 a(values[0], values[1], values[2]), b(values[3], values[4], values[5]);
        if ((b - a).norm() == 0) fail(at, "the instance's rotation axis has two equal points");
        rotation_ = {a, (b - a).normalized(), values[6] * std::numbers::pi / 180.0};
      } else {
        fail(at, "an instance's data is a translation (3 numbers) and a rotation (7 numbers)");
      }
      ++placement_line;
    });
  }

  std::optional<Keyword> read_nodes(const Keyword& k) {
    if (const std::string* system = k.find("SYSTEM"); system && upper(*system) != "R")
      fail(k.line, fmt::format("*NODE, SYSTEM={}: only rectangular coordinates are read", printable(*system)));
    if (!in_mesh_numbering()) {
      return read_data([&](std::string_view, std::size_t) { ++report_.skipped["abaqus nodes at assembly level"]; });
    }
    NamedSet* set = set_named_on(k, "NSET", node_sets_);
    return read_data([&](std::string_view line, std::size_t at) {
      const auto& f = fields(line);
      const std::uint64_t id = positive_integer(f[0], at, "node number");
      Vec3 p = Vec3::Zero();
      for (std::size_t i = 1; i < std::min<std::size_t>(f.size(), 4); ++i) p[static_cast<int>(i - 1)] = coordinate(f[i], at);
      nodes_.push_back(id);
      node_lines_.push_back(at);
      points_.push_back(p);
      if (set) set->members.push_back(id);
    });
  }

  std::optional<Keyword> read_elements(const Keyword& k) {
    const std::string* type_parameter = k.find("TYPE");
    if (type_parameter == nullptr) fail(k.line, "*ELEMENT without TYPE=");
    const std::string type = upper(*type_parameter);
    if (!in_mesh_numbering()) {
      return read_data([&](std::string_view, std::size_t) { ++report_.skipped["abaqus elements at assembly level"]; });
    }
    const ElementKind kind = is_brick(type) ? ElementKind::brick : is_quad(type) ? ElementKind::quad : ElementKind::other;
    const std::optional<std::size_t> nodes = kind == ElementKind::brick ? std::optional<std::size_t>(8)
                                             : kind == ElementKind::quad ? std::optional<std::size_t>(4)
                                                                         : solid_nodes(type);
    NamedSet* set = set_named_on(k, "ELSET", element_sets_);
    // An element's numbers may go on over several lines: until it has all its nodes when the type says how
    // many, else while a line ends with a comma.
    std::vector<std::uint64_t> record;
    std::size_t record_line = 0;
    std::optional<Keyword> next = read_data([&](std::string_view line, std::size_t at) {
      if (record.empty()) record_line = at;
      for (std::string_view field : fields(line)) {
        if (field.empty()) fail(at, "an empty field in an element's node list");
        record.push_back(positive_integer(field, at, record.empty() ? "element number" : "node number"));
      }
      const bool complete = nodes ? record.size() >= *nodes + 1 : line.back() != ',';
      if (!complete) return;
      if (nodes && record.size() > *nodes + 1)
        fail(record_line, fmt::format("element {} of type {} lists {} nodes, not {}", record[0], type, record.size() - 1, *nodes));
      add_element(record, kind, type, record_line);
      if (set) set->members.push_back(record[0]);
      record.clear();
    });
    if (!record.empty())
      fail(record_line, fmt::format("element {} of type {} lists {} nodes, not {}", record[0], type, record.size() - 1,
                                    nodes.value_or(record.size() - 1)));
    return next;
  }

  void add_element(const std::vector<std::uint64_t>& record, ElementKind kind, const std::string& type, std::size_t line) {
    element_numbers_.push_back(record[0]);
    element_lines_.push_back(line);
    element_hex_.push_back(kind == ElementKind::brick ? static_cast<std::uint32_t>(hex_nodes_.size()) : TagMap::none);
    element_quad_.push_back(kind == ElementKind::quad ? static_cast<std::uint32_t>(quad_nodes_.size()) : TagMap::none);
    if (kind == ElementKind::other) {
      ++report_.skipped["abaqus element type " + type];
    } else if (kind == ElementKind::brick) {
      std::array<std::uint64_t, 8> corners{};
      std::copy(record.begin() + 1, record.end(), corners.begin());
      hex_nodes_.push_back(corners);
      hex_numbers_.push_back(record[0]);
      hex_lines_.push_back(line);
    } else {
      std::array<std::uint64_t, 4> corners{};
      std::copy(record.begin() + 1, record.end(), corners.begin());
      quad_nodes_.push_back(corners);
      quad_numbers_.push_back(record[0]);
      quad_lines_.push_back(line);
    }
  }

  // The set a NSET= or ELSET= parameter names (its members are added as the data is read), or nullptr.
  template <class Set>
  Set* set_named_on(const Keyword& k, const char* parameter, SetTable<Set>& table) {
    const std::string* name = k.find(parameter);
    if (name == nullptr || name->empty()) return nullptr;
    bool fresh = false;
    return &table.define(*name, k.line, fresh);
  }

  std::optional<Keyword> read_set(const Keyword& k, SetTable<NamedSet>& table, const char* kind) {
    const char* parameter = &table == &node_sets_ ? "NSET" : "ELSET";
    const std::string* name = k.find(parameter);
    if (name == nullptr || name->empty()) fail(k.line, fmt::format("*{} without {}=", parameter, parameter));
    // At assembly level a set without INSTANCE= holds assembly-level entities (reference points).
    const bool own_numbering = in_mesh_numbering() || k.find("INSTANCE") != nullptr;
    bool fresh = false;
    NamedSet& set = table.define(*name, k.line, fresh);
    if (k.find("INTERNAL") != nullptr || !own_numbering) set.gives_labels = false;
    const bool generate = k.find("GENERATE") != nullptr;
    return read_data([&](std::string_view line, std::size_t at) {
      const auto& f = fields(line);
      if (generate) {
        if (f.size() < 2 || f.size() > 3) fail(at, "a GENERATE line is: first, last[, increment]");
        const std::uint64_t first = positive_integer(f[0], at, "first number");
        const std::uint64_t last = positive_integer(f[1], at, "last number");
        const std::uint64_t step = f.size() == 3 ? positive_integer(f[2], at, "increment") : 1;
        if (last < first) fail(at, fmt::format("GENERATE from {} down to {}", first, last));
        // Nothing is allocated for a range the file could not define.
        if ((last - first) / step >= total_bytes_) fail(at, fmt::format("GENERATE range {}-{} is larger than the file", first, last));
        spend((last - first) / step + 1, at);
        for (std::uint64_t i = first; i <= last; i += step) set.members.push_back(i);
        return;
      }
      for (std::string_view field : f) {
        if (field.empty()) continue;
        if (field.front() >= '0' && field.front() <= '9') {
          set.members.push_back(positive_integer(field, at, "number"));
          continue;
        }
        const NamedSet* other = table.find(field);
        if (other == nullptr) fail(at, fmt::format("'{}' is no {} defined before this line", printable(field), kind));
        spend(other->members.size(), at);
        const std::vector<std::uint64_t> copy = other->members;  // `other` may be `set`
        set.members.insert(set.members.end(), copy.begin(), copy.end());
      }
    });
  }

  std::optional<Keyword> read_surface(const Keyword& k) {
    const std::string* type = k.find("TYPE");
    if (type && upper(*type) != "ELEMENT") {
      ++report_.skipped["abaqus surfaces of TYPE=" + upper(*type)];
      return skip_data();
    }
    const std::string* name = k.find("NAME");
    if (name == nullptr || name->empty()) fail(k.line, "*SURFACE without NAME=");
    bool fresh = false;
    Surface& surface = surfaces_.define(*name, k.line, fresh);
    if (k.find("INTERNAL") != nullptr) surface.gives_labels = false;
    return read_data([&](std::string_view line, std::size_t at) {
      const auto& f = fields(line);
      const std::string side = f.size() >= 2 ? upper(f[1]) : std::string();
      if (side.size() != 2 || side[0] != 'S' || side[1] < '1' || side[1] > '6') {
        ++report_.skipped["abaqus surface lines without a brick side S1-S6"];
        return;
      }
      SurfaceEntry entry;
      entry.side = side[1] - '1';
      entry.line = at;
      if (!f[0].empty() && f[0].front() >= '0' && f[0].front() <= '9') {
        entry.elements.push_back(positive_integer(f[0], at, "element number"));
      } else {
        const NamedSet* set = element_sets_.find(f[0]);
        if (set == nullptr) fail(at, fmt::format("'{}' is no element set defined before this line", printable(f[0])));
        spend(set->members.size(), at);
        entry.elements = set->members;
      }
      surface.entries.push_back(std::move(entry));
    });
  }

  // ---- the mesh ---------------------------------------------------------------------------------------------

  ReadResult finish() {
    TagMap node_index;
    node_index.build(nodes_);
    if (node_index.has_duplicate()) fail_twice("node", nodes_, node_lines_, node_index.duplicate());
    TagMap element_index;
    element_index.build(element_numbers_);
    if (element_index.has_duplicate()) fail_twice("element", element_numbers_, element_lines_, element_index.duplicate());

    HexMeshSource source;
    source.points = std::move(points_);
    place_instance(source.points);
    source.hexes.reserve(hex_nodes_.size());
    for (std::size_t h = 0; h < hex_nodes_.size(); ++h)
      source.hexes.push_back(corner_indices(node_index, hex_nodes_[h], hex_numbers_[h], hex_lines_[h]));
    std::vector<std::array<std::uint32_t, 4>> quads;
    for (std::size_t q = 0; q < quad_nodes_.size(); ++q)
      quads.push_back(corner_indices(node_index, quad_nodes_[q], quad_numbers_[q], quad_lines_[q]));

    // Element sets label hexes and, through their quad elements, faces; node sets label vertices.
    const auto in_element_set = [&](std::uint64_t n) {
      const std::uint32_t e = element_index.find(n);
      if (e == TagMap::none) return Member{};
      return Member{true, element_hex_[e], element_quad_[e]};
    };
    const Labelling elements = labelling(element_sets_, "element set", in_element_set);
    source.hex_labels = labels_by_smallest_set(elements, &Member::hex, source.hexes.size(), "hexes");
    std::vector<FaceCandidate> faces;
    std::vector<char> quad_used(quads.size(), 0);
    std::vector<int> quad_labels_taken;  // the surfaces' labels must not collide with these
    for (std::size_t s = 0; s < elements.members.size(); ++s)
      for (const Member& m : elements.members[s]) {
        if (m.quad == TagMap::none) continue;
        quad_used[m.quad] = 1;
        faces.push_back({elements.members[s].size(), s, quads[m.quad], elements.label[s], quad_numbers_[m.quad]});
        quad_labels_taken.push_back(elements.label[s]);
      }
    const auto unused = static_cast<std::size_t>(std::count(quad_used.begin(), quad_used.end(), 0));
    if (unused > 0) report_.skipped["abaqus quad elements in no element set"] += unused;
    const Labelling nodes = labelling(node_sets_, "node set", [&](std::uint64_t n) {
      const std::uint32_t v = node_index.find(n);
      return Member{v != TagMap::none, v, TagMap::none};
    });
    source.point_labels = labels_by_smallest_set(nodes, &Member::hex, source.points.size(), "vertices");
    add_surface_faces(source.hexes, element_index, element_sets_.sets().size(), quad_labels_taken, faces);
    give_face_labels(faces, source);
    report_.format = "abaqus";
    return detail::build_read_result(std::move(source), std::move(report_));
  }

  template <std::size_t N>
  std::array<std::uint32_t, N> corner_indices(const TagMap& node_index, const std::array<std::uint64_t, N>& nodes,
                                              std::uint64_t element, std::size_t line) const {
    std::array<std::uint32_t, N> corners{};
    for (std::size_t i = 0; i < N; ++i) {
      corners[i] = node_index.find(nodes[i]);
      if (corners[i] == TagMap::none) fail(line, fmt::format("element {}: node {} is not defined", element, nodes[i]));
    }
    return corners;
  }

  // Fails at the second definition of `number`.
  [[noreturn]] void fail_twice(const char* what, const std::vector<std::uint64_t>& numbers,
                               const std::vector<std::size_t>& lines, std::uint64_t number) const {
    const auto first = std::find(numbers.begin(), numbers.end(), number);
    const auto second = std::find(first + 1, numbers.end(), number);
    fail(lines[static_cast<std::size_t>(second - numbers.begin())],
         fmt::format("{} {} is defined twice (first on {})", what, number, where(lines[static_cast<std::size_t>(first - numbers.begin())])));
  }

  // The instance's placement: first the translation, then the rotation about the axis through a and b.
  void place_instance(std::vector<Vec3>& points) const {
    if (translation_.isZero() && rotation_.angle == 0) return;
    const Eigen::AngleAxisd turn(rotation_.angle, rotation_.axis);
    for (Vec3& p : points) p = rotation_.point + turn * (p + translation_ - rotation_.point);
  }

  // A set's member as what it labels: a hex or vertex (`hex`, by position), a quad element (`quad`), or,
  // for an element of another type, neither; `defined` is false for a number the file does not define.
  struct Member {
    bool defined = false;
    std::uint32_t hex = TagMap::none;
    std::uint32_t quad = TagMap::none;
  };

  // The sets of one kind resolved: each set's members that label something, its label (0: none), and the
  // sets from the largest to the smallest (of equal sizes, in file order), the order in which labels are
  // given: the smallest set's label is the one kept, and of equal sets the later one's.
  struct Labelling {
    std::vector<std::vector<Member>> members;
    std::vector<int> label;
    std::vector<std::size_t> largest_first;
  };

  // Resolves the sets of one kind and numbers those that label something (number_sets).
  template <class Resolve>
  Labelling labelling(const SetTable<NamedSet>& table, const char* kind, Resolve resolve) {
    const std::vector<NamedSet>& sets = table.sets();
    Labelling result;
    result.members.resize(sets.size());
    for (std::size_t s = 0; s < sets.size(); ++s) {
      if (!sets[s].gives_labels) continue;
      std::size_t missing = 0;
      for (std::uint64_t n : sets[s].members) {
        const Member m = resolve(n);
        if (!m.defined) ++missing;
        else if (m.hex != TagMap::none || m.quad != TagMap::none) result.members[s].push_back(m);
      }
      if (missing > 0)
        warn("abaqus-set-member-missing", fmt::format("{} {} ({}) lists {} numbers that the file does not define; "
                                                      "they were left out", kind, sets[s].name, where(sets[s].line), missing));
    }
    std::vector<bool> labels_something(sets.size());
    for (std::size_t s = 0; s < sets.size(); ++s) labels_something[s] = !result.members[s].empty();
    result.label = number_sets(sets, labels_something, kind);
    result.largest_first.resize(sets.size());
    std::iota(result.largest_first.begin(), result.largest_first.end(), 0);
    std::stable_sort(result.largest_first.begin(), result.largest_first.end(), [&](std::size_t a, std::size_t b) {
      const std::size_t na = result.members[a].size(), nb = result.members[b].size();
      return na > nb || (na == nb && a < b);
    });
    return result;
  }

  // The label of each set (0 for those that label nothing): LABEL_n gives n, the others the smallest labels
  // neither so given nor in `taken`, in file order, each reported in named_labels as "KIND NAME".
  template <class Set>
  std::vector<int> number_sets(const std::vector<Set>& sets, const std::vector<bool>& labels_something, const char* kind,
                               std::vector<int> taken = {}) {
    std::vector<int> label(sets.size(), 0);
    for (std::size_t s = 0; s < sets.size(); ++s)
      if (const std::optional<int> n = label_in_name(sets[s].name); n && labels_something[s]) {
        label[s] = *n;
        taken.push_back(*n);
      }
    std::sort(taken.begin(), taken.end());
    int next = 1;
    for (std::size_t s = 0; s < sets.size(); ++s) {
      if (!labels_something[s] || label[s] != 0) continue;
      while (std::binary_search(taken.begin(), taken.end(), next)) ++next;
      label[s] = next++;
      report_.named_labels[fmt::format("{} {}", kind, sets[s].name)] = label[s];
    }
    return label;
  }

  // n for a name LABEL_n (any case), as hexdual writes its sets.
  static std::optional<int> label_in_name(const std::string& name) {
    const std::string upper_name = upper(name);
    if (!upper_name.starts_with("LABEL_")) return std::nullopt;
    int n = 0;
    const char* end = upper_name.data() + upper_name.size();
    const auto [stop, error] = std::from_chars(upper_name.data() + 6, end, n);
    if (error != std::errc() || stop != end || n == 0) return std::nullopt;
    return n;
  }

  // A label per entity (`field` of each member: its hex or vertex), the smallest set's where several hold
  // it; empty when no set labels any.
  std::vector<int> labels_by_smallest_set(const Labelling& sets, std::uint32_t Member::*field, std::size_t count,
                                          const char* what) {
    std::vector<int> labels;
    std::vector<char> in_several;
    for (std::size_t s : sets.largest_first)
      for (const Member& m : sets.members[s]) {
        const std::uint32_t i = m.*field;
        if (i == TagMap::none) continue;
        if (labels.empty()) {
          labels.assign(count, 0);
          in_several.assign(count, 0);
        }
        if (labels[i] != 0 && labels[i] != sets.label[s]) in_several[i] = 1;
        labels[i] = sets.label[s];
      }
    if (const auto relabelled = std::count(in_several.begin(), in_several.end(), 1); relabelled > 0)
      warn("abaqus-overlapping-sets", fmt::format("{} {} are in several labelled sets; each kept the label of its "
                                                  "smallest set (of equal sets, the later one)", relabelled, what));
    return labels;
  }

  // A face some set labels: the set's size and position (surfaces after the element sets), the face's
  // corners, the label and the element it is (or is a side of), for findings.
  struct FaceCandidate {
    std::size_t set_size;
    std::size_t set_order;
    std::array<std::uint32_t, 4> corners;
    int label;
    std::uint64_t element;
  };

  // The faces of the element-based surfaces, numbered as sets so that their labels are none of `taken`.
  void add_surface_faces(const std::vector<std::array<std::uint32_t, 8>>& hexes, const TagMap& element_index,
                         std::size_t order_offset, const std::vector<int>& taken, std::vector<FaceCandidate>& candidates) {
    const std::vector<Surface>& surfaces = surfaces_.sets();
    std::vector<std::vector<std::pair<std::array<std::uint32_t, 4>, std::uint64_t>>> faces(surfaces.size());
    for (std::size_t s = 0; s < surfaces.size(); ++s) {
      if (!surfaces[s].gives_labels) continue;
      std::size_t missing = 0;
      for (const SurfaceEntry& entry : surfaces[s].entries)
        for (std::uint64_t n : entry.elements) {
          const std::uint32_t e = element_index.find(n);
          if (e == TagMap::none) {
            ++missing;
            continue;
          }
          const std::uint32_t h = element_hex_[e];
          if (h == TagMap::none) {
            ++report_.skipped["abaqus surface faces of elements that are not bricks"];
            continue;
          }
          std::array<std::uint32_t, 4> face{};
          for (std::size_t i = 0; i < 4; ++i)
            face[i] = hexes[h][static_cast<std::size_t>(brick_sides[static_cast<std::size_t>(entry.side)][i])];
          faces[s].emplace_back(face, n);
        }
      if (missing > 0)
        warn("abaqus-set-member-missing", fmt::format("surface {} ({}) names {} elements that the file does not "
                                                      "define; they were left out", surfaces[s].name, where(surfaces[s].line), missing));
    }
    std::vector<bool> labels_something(surfaces.size());
    for (std::size_t s = 0; s < surfaces.size(); ++s) labels_something[s] = !faces[s].empty();
    const std::vector<int> label = number_sets(surfaces, labels_something, "surface", taken);
    for (std::size_t s = 0; s < surfaces.size(); ++s)
      for (const auto& [corners, element] : faces[s]) candidates.push_back({faces[s].size(), order_offset + s, corners, label[s], element});
  }

  // Gives each face one label, its smallest set's (of equal sets, the later one's), and lists the faces for
  // the builder.
  void give_face_labels(std::vector<FaceCandidate>& candidates, HexMeshSource& source) {
    std::stable_sort(candidates.begin(), candidates.end(), [](const FaceCandidate& a, const FaceCandidate& b) {
      return a.set_size > b.set_size || (a.set_size == b.set_size && a.set_order < b.set_order);
    });
    std::map<std::array<std::uint32_t, 4>, std::size_t> position;  // by sorted corners
    std::vector<char> in_several;
    for (const FaceCandidate& c : candidates) {
      std::array<std::uint32_t, 4> key = c.corners;
      std::sort(key.begin(), key.end());
      const auto [it, fresh] = position.try_emplace(key, source.faces.size());
      if (fresh) {
        source.faces.push_back(c.corners);
        source.face_labels.push_back(c.label);
        source.face_numbers.push_back(c.element);
        in_several.push_back(0);
      } else if (source.face_labels[it->second] != c.label) {
        in_several[it->second] = 1;
        source.face_labels[it->second] = c.label;
      }
    }
    if (const auto relabelled = std::count(in_several.begin(), in_several.end(), 1); relabelled > 0)
      warn("abaqus-overlapping-sets", fmt::format("{} faces are in several labelled sets or surfaces; each kept the "
                                                  "label of its smallest (of equal ones, the later one)", relabelled));
    source.face_element = "element";
  }

  void warn(const char* code, std::string message) {
    Finding finding;
    finding.severity = Severity::warning;
    finding.code = code;
    finding.message = std::move(message);
    report_.findings.push_back(std::move(finding));
  }

  // The text being read: the file, then the included files open inside it, innermost last.
  struct OpenText {
    std::string_view text;
    std::size_t file;  // index into sources_
    std::size_t pos = 0;
    std::size_t line = 0;
  };
  std::string_view text_;  // the file read
  const ReadOptions& options_;
  std::vector<OpenText> open_;
  std::list<std::string> included_;  // the included files' texts (a list: views into them stay valid)
  std::vector<std::string> sources_;  // by file: its name in messages
  std::size_t total_bytes_ = text_.size();
  std::size_t progress_step_;
  std::size_t reported_ = 0;  // position at the last progress report
  std::uint64_t entries_left_ = 8 * std::uint64_t{text_.size()} + 4096;  // see spend()
  std::vector<std::string_view> fields_;
  ReadReport report_;

  Scope scope_ = Scope::model;
  std::optional<std::pair<std::string, std::size_t>> part_;  // name and line
  std::size_t instance_line_ = 0;
  Vec3 translation_ = Vec3::Zero();
  struct Rotation {
    Vec3 point = Vec3::Zero();
    Vec3 axis = Vec3::UnitZ();
    double angle = 0;  // radians
  } rotation_;

  std::vector<std::uint64_t> nodes_;  // node numbers, in file order
  std::vector<std::size_t> node_lines_;
  std::vector<Vec3> points_;
  std::vector<std::uint64_t> element_numbers_;  // every element, in file order
  std::vector<std::size_t> element_lines_;
  std::vector<std::uint32_t> element_hex_;      // by element: its hex, or none for another type
  std::vector<std::uint32_t> element_quad_;     // by element: its quad element, or none
  std::vector<std::array<std::uint64_t, 4>> quad_nodes_;
  std::vector<std::uint64_t> quad_numbers_;
  std::vector<std::size_t> quad_lines_;
  std::vector<std::array<std::uint64_t, 8>> hex_nodes_;
  std::vector<std::uint64_t> hex_numbers_;
  std::vector<std::size_t> hex_lines_;
  SetTable<NamedSet> node_sets_;
  SetTable<NamedSet> element_sets_;
  SetTable<Surface> surfaces_;
};

}  // namespace

ReadResult read_abaqus(std::string_view text, const std::string& source, const ReadOptions& options) {
  return AbaqusReader(text, source, options).read();
}

void write_abaqus(std::ostream& out, const HexMesh& mesh, const WriteOptions& options) {
  detail::write_abaqus_lists(out, detail::export_vertex_lists(mesh, "Abaqus .inp"), options);
}

namespace detail {

namespace {

// Each labelled face as (element, side): the hex whose side it is, preferring the hex it faces out of (the
// writer's faces are listed outward, Abaqus's sides inward).
std::vector<std::pair<std::size_t, int>> faces_as_sides(const HexMeshSource& lists) {
  const auto key = [](std::array<std::uint32_t, 4> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  struct KeyHash {
    std::size_t operator()(const std::array<std::uint32_t, 4>& v) const {
      std::size_t h = 0;
      for (std::uint32_t x : v) h = h * 0x9e3779b97f4a7c15ULL + x;
      return h;
    }
  };
  std::unordered_map<std::array<std::uint32_t, 4>, std::vector<std::size_t>, KeyHash> faces_on;
  for (std::size_t f = 0; f < lists.faces.size(); ++f) faces_on[key(lists.faces[f])].push_back(f);
  std::vector<std::pair<std::size_t, int>> sides(lists.faces.size(), {0, -1});
  std::vector<char> outward(lists.faces.size(), 0);
  for (std::size_t h = 0; h < lists.hexes.size() && !faces_on.empty(); ++h)
    for (int s = 0; s < 6; ++s) {
      std::array<std::uint32_t, 4> side{};
      for (int i = 0; i < 4; ++i) side[static_cast<std::size_t>(i)] = lists.hexes[h][static_cast<std::size_t>(brick_sides[static_cast<std::size_t>(s)][static_cast<std::size_t>(i)])];
      const auto found = faces_on.find(key(side));
      if (found == faces_on.end()) continue;
      for (std::size_t f : found->second) {
        // Outward: the face goes around opposite to the side (the side's corner after face[0] is face[3]).
        const auto& face = lists.faces[f];
        const auto at = std::find(side.begin(), side.end(), face[0]) - side.begin();
        const bool out = side[static_cast<std::size_t>((at + 1) % 4)] == face[3];
        if (sides[f].second < 0 || (out && !outward[f])) {
          sides[f] = {h, s};
          outward[f] = out;
        }
      }
    }
  for (const auto& [h, s] : sides)
    if (s < 0) throw std::logic_error("write_abaqus: a labelled face is no side of a hex");
  return sides;
}

// "*KEYWORD, NAME=LABEL_n" and the numbers of the members, 16 to a line (Abaqus's limit).
void write_numbers(fmt::memory_buffer& buffer, const std::vector<std::size_t>& numbers) {
  auto to = std::back_inserter(buffer);
  for (std::size_t i = 0; i < numbers.size(); ++i)
    fmt::format_to(to, "{}{}", numbers[i], i + 1 == numbers.size() ? "\n" : (i % 16 == 15 ? ",\n" : ", "));
}

template <class Labels>
std::map<int, std::vector<std::size_t>> numbers_by_label(const Labels& labels) {
  std::map<int, std::vector<std::size_t>> by_label;
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] != 0) by_label[labels[i]].push_back(i + 1);
  return by_label;
}

}  // namespace

void write_abaqus_lists(std::ostream& out, const HexMeshSource& lists, const WriteOptions& options) {
  const WriteProgress progress(options, lists.points.size() + lists.hexes.size());
  const std::vector<std::pair<std::size_t, int>> sides = faces_as_sides(lists);
  fmt::memory_buffer buffer;
  auto to = std::back_inserter(buffer);
  fmt::format_to(to, "*HEADING\nhexdual: {} nodes, {} hexes\n*NODE\n", lists.points.size(), lists.hexes.size());
  for (std::size_t i = 0; i < lists.points.size(); ++i) {
    const Vec3& p = lists.points[i];
    fmt::format_to(to, "{}, {}, {}, {}\n", i + 1, p.x(), p.y(), p.z());
    flush_buffer(out, buffer, flush_threshold);
    progress.item(i);
  }
  fmt::format_to(to, "*ELEMENT, TYPE=C3D8\n");
  for (std::size_t i = 0; i < lists.hexes.size(); ++i) {
    const auto& h = lists.hexes[i];
    fmt::format_to(to, "{}, {}, {}, {}, {}, {}, {}, {}, {}\n", i + 1, h[0] + 1, h[1] + 1, h[2] + 1, h[3] + 1, h[4] + 1,
                   h[5] + 1, h[6] + 1, h[7] + 1);
    flush_buffer(out, buffer, flush_threshold);
    progress.item(lists.points.size() + i);
  }
  for (const auto& [label, nodes] : numbers_by_label(lists.point_labels)) {
    fmt::format_to(to, "*NSET, NSET=LABEL_{}\n", label);
    write_numbers(buffer, nodes);
  }
  for (const auto& [label, hexes] : numbers_by_label(lists.hex_labels)) {
    fmt::format_to(to, "*ELSET, ELSET=LABEL_{}\n", label);
    write_numbers(buffer, hexes);
  }
  std::map<int, std::vector<std::size_t>> faces_by_label;
  for (std::size_t f = 0; f < lists.faces.size(); ++f) faces_by_label[lists.face_labels[f]].push_back(f);
  for (const auto& [label, faces] : faces_by_label) {
    fmt::format_to(to, "*SURFACE, TYPE=ELEMENT, NAME=LABEL_{}\n", label);
    for (std::size_t f : faces) fmt::format_to(to, "{}, S{}\n", sides[f].first + 1, sides[f].second + 1);
    flush_buffer(out, buffer, flush_threshold);
  }
  flush_buffer(out, buffer);
  progress.finish();
}

}  // namespace detail

}  // namespace hexdual
