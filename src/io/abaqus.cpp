#include "hexdual/io/abaqus.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <list>
#include <map>
#include <set>
#include <numbers>
#include <numeric>
#include <optional>
#include <type_traits>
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

// n for a name LABEL_n (any case), as hexdual writes its sets.
std::optional<int> label_in_name(const std::string& name) {
  const std::string upper_name = upper(name);
  if (!upper_name.starts_with("LABEL_")) return std::nullopt;
  int n = 0;
  const char* end = upper_name.data() + upper_name.size();
  const auto [stop, error] = std::from_chars(upper_name.data() + 6, end, n);
  if (error != std::errc() || stop != end || n == 0) return std::nullopt;
  return n;
}

// A keyword line: "*Element, type=C3D8R, elset=Steel".
struct Keyword {
  std::string name;  // upper case without blanks: "ELEMENT", "ENDPART"
  std::vector<std::pair<std::string, std::string>> parameters;  // key in upper case, value as written (quotes kept)
  std::size_t line = 0;

  /// The value of parameter `key`, which the file may abbreviate to 3 letters or more (GEN for GENERATE).
  [[nodiscard]] const std::string* find(std::string_view key) const {
    for (const auto& [k, v] : parameters)
      if (k == key || (k.size() >= 3 && key.starts_with(k))) return &v;
    return nullptr;
  }
};

// The keywords the reader acts on, which a file may abbreviate (*ELEM for *ELEMENT): a name of 4 letters or
// more that begins exactly one of them is taken for it.
constexpr std::array<std::string_view, 22> known_keywords{
    "NODE", "ELEMENT", "NSET", "ELSET", "SURFACE", "PART", "ENDPART", "ASSEMBLY", "ENDASSEMBLY", "INSTANCE",
    "ENDINSTANCE", "INCLUDE", "HEADING",
    // These make or move nodes and elements in ways the reader does not follow: refused.
    "SYSTEM", "NGEN", "NFILL", "NCOPY", "NMAP", "ELGEN", "ELCOPY", "PARAMETER", "SYMMETRICMODELGENERATION"};

std::string full_keyword(std::string name) {
  if (std::find(known_keywords.begin(), known_keywords.end(), name) != known_keywords.end() || name.size() < 4) return name;
  std::string_view match;
  for (std::string_view known : known_keywords)
    if (known.starts_with(name)) {
      if (!match.empty()) return name;  // ambiguous
      match = known;
    }
  return match.empty() ? name : std::string(match);
}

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
      keyword.name = full_keyword(std::move(keyword.name));
      first = false;
    } else if (!field.empty()) {
      const std::size_t equals = field.find('=');
      std::string key;
      for (char c : upper(trim(field.substr(0, equals))))
        if (c != ' ' && c != '\t') key += c;
      const std::string_view value = equals == std::string_view::npos ? std::string_view() : trim(field.substr(equals + 1));
      keyword.parameters.emplace_back(std::move(key), std::string(value));
    }
    start = comma + 1;
  }
  return keyword;
}

// Sets are named in one of two namespaces: the part's (or the model's, without parts) and the assembly's.
enum class Namespace { part, assembly };

// A named set or surface as the file gives it: its members (numbers, or earlier sets' names resolved).
struct NamedSet {
  std::string name;          // as written, without quotes
  std::size_t line = 0;      // where it was first defined
  std::size_t order = 0;     // definitions before it, of sets and surfaces of any kind
  bool gives_labels = true;  // not INTERNAL
  bool of_nodes = false;     // a node set
  bool on_element_line = false;  // named by ELSET= on *ELEMENT
  Namespace space = Namespace::part;
  std::string nodes_of_elements;  // a node set given as ELSET=: that element set's name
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
  std::size_t order = 0;
  Namespace space = Namespace::part;
  bool gives_labels = true;
  std::vector<SurfaceEntry> entries;
};

// Abaqus names: case and blanks do not count, unless the name is in quotes.
std::string name_key(std::string_view name) {
  name = trim(name);
  if (name.size() >= 2 && name.front() == '"' && name.back() == '"') return std::string(name.substr(1, name.size() - 2));
  std::string key;
  for (char c : upper(name))
    if (c != ' ' && c != '\t') key += c;
  return key;
}

std::string_view unquoted(std::string_view name) {
  name = trim(name);
  return name.size() >= 2 && name.front() == '"' && name.back() == '"' ? name.substr(1, name.size() - 2) : name;
}

// The sets of one kind by name, in the order they were first defined.
template <class Set>
class SetTable {
 public:
  Set& define(std::string_view name, std::size_t line, Namespace space, std::size_t order) {
    const std::string key = name_key(name);
    const auto [it, inserted] = index_.try_emplace(std::pair{space, key}, sets_.size());
    if (inserted) {
      sets_.emplace_back();
      Set& set = sets_.back();
      set.name = std::string(unquoted(name));
      if (space == Namespace::assembly && index_.count({Namespace::part, key}) != 0) set.name += " (assembly)";
      set.line = line;
      set.order = order;
      set.space = space;
    }
    return sets_[it->second];
  }
  /// The set `name` names from `space`: "Part-1-1.Set-1" is the part's Set-1; a plain name is looked up in
  /// `space`, then in the other namespace. nullptr when there is none.
  [[nodiscard]] const Set* find(std::string_view name, Namespace space, bool only_in_space = false) const {
    name = trim(name);
    if (name.empty()) return nullptr;
    const std::size_t dot = name.front() == '"' ? std::string_view::npos : name.rfind('.');
    if (dot != std::string_view::npos) return find_key({Namespace::part, name_key(name.substr(dot + 1))});
    const std::string key = name_key(name);
    const Set* found = find_key({space, key});
    if (found || only_in_space) return found;
    return find_key({space == Namespace::part ? Namespace::assembly : Namespace::part, key});
  }
  [[nodiscard]] const std::vector<Set>& sets() const { return sets_; }
  [[nodiscard]] std::vector<Set>& sets() { return sets_; }

 private:
  [[nodiscard]] const Set* find_key(const std::pair<Namespace, std::string>& key) const {
    const auto it = index_.find(key);
    return it == index_.end() ? nullptr : &sets_[it->second];
  }
  std::map<std::pair<Namespace, std::string>, std::size_t> index_;
  std::vector<Set> sets_;
};

// Where in an Abaqus/CAE file the reader is.
enum class Scope { model, part, assembly, instance };

class AbaqusReader {
 public:
  AbaqusReader(std::string_view text, const std::string& source, const ReadOptions& options)
      : text_(text), options_(options), progress_step_(std::max<std::size_t>(text.size() / 100, 1)) {
    open_.push_back({text, 0});
    if (text.starts_with("\xEF\xBB\xBF")) open_.back().pos = 3;  // a UTF-8 byte order mark
    sources_.push_back(source);
  }

  ReadResult read() {
    reserve_for_lines(static_cast<std::size_t>(std::count(text_.begin(), text_.end(), '\n')) + 1);
    std::optional<Keyword> keyword = next_keyword_or_data_error();
    while (keyword) keyword = read_keyword(*keyword);
    if (!mesh_keyword_seen_) fail(0, "no *NODE or *ELEMENT in the model or a part: not an Abaqus input file with a mesh");
    if (hex_nodes_.empty() && !element_numbers_.empty())
      fail(0, fmt::format("none of the file's {} elements is an 8-node brick: not a hex mesh", element_numbers_.size()));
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
        included_.pop_back();  // nothing points into it any more: names and keywords are copies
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
      if (line.front() == '*' && parse_keyword(line, place).name == "INCLUDE") {
        open_input(keyword_at(line, place));
        continue;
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
    // A few files including each other ten times over would open billions of files.
    if (++opened_ > 1000) fail(k.line, "more than 1000 files opened by *INCLUDE and INPUT=: do the files include each other?");
    const std::string name(unquoted(*input));
    try {
      included_.push_back(options_.open_included(name));
    } catch (const std::exception& error) {
      fail(k.line, fmt::format("*{}, INPUT={}: {}", k.name, printable(name), error.what()));
    }
    sources_.push_back(name);
    total_bytes_ += included_.back().size();
    entries_left_ += 8 * std::uint64_t{included_.back().size()};
    open_.push_back({included_.back(), sources_.size() - 1});
    if (included_.back().starts_with("\xEF\xBB\xBF")) open_.back().pos = 3;  // a UTF-8 byte order mark
  }

  // The data lines after a keyword, each passed to `take(line, at)`, up to the next keyword.
  template <class Take>
  std::optional<Keyword> read_data(Take take) {
    while (auto line = next_line()) {
      if (line->first.front() == '*') return keyword_at(line->first, line->second);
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
    return keyword_at(line->first, line->second);
  }

  // The keyword on `line`, with the lines it goes on to: a keyword line that ends in a comma continues on
  // the next.
  Keyword keyword_at(std::string_view line, std::size_t place) {
    if (line.back() != ',') return parse_keyword(line, place);
    std::string text(line);
    while (text.back() == ',') {
      const auto more = next_line();
      if (!more) break;
      if (more->first.front() == '*') fail(more->second, "the keyword line before this one ends in a comma, so this line should go on with its parameters");
      text += more->first;
    }
    return parse_keyword(text, place);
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
    if (field.size() > 1 && field.front() == '+') field.remove_prefix(1);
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
    if (error != std::errc() || end != field.data() + field.size()) {
      // Abaqus also takes Fortran's D exponent (1.5D-3), as older decks write it.
      std::string e_exponent(field);
      std::replace_if(e_exponent.begin(), e_exponent.end(), [](char c) { return c == 'D' || c == 'd'; }, 'E');
      const char* last = e_exponent.data() + e_exponent.size();
      const auto parsed = std::from_chars(e_exponent.data(), last, value);
      if (e_exponent == field || parsed.ec != std::errc() || parsed.ptr != last)
        fail(line, fmt::format("'{}' is not a coordinate", printable(field)));
    }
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
    if (k.name == "SYSTEM" || k.name == "NGEN" || k.name == "NFILL" || k.name == "NCOPY" || k.name == "NMAP" ||
        k.name == "ELGEN" || k.name == "ELCOPY" || k.name == "SYMMETRICMODELGENERATION")
      fail(k.line, fmt::format("*{} makes or moves nodes or elements, which hexdual does not follow: give them as "
                               "*NODE and *ELEMENT data", k.name));
    if (k.name == "PARAMETER") fail(k.line, "*PARAMETER: parametrized input is not read; give the values themselves");
    // An empty mesh has them, empty; nodes at assembly level (reference points) are no mesh.
    if ((k.name == "NODE" || k.name == "ELEMENT") && in_mesh_numbering()) mesh_keyword_seen_ = true;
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

  void refuse_inside_instance(const Keyword& k) const {
    if (scope_ == Scope::instance)
      fail(k.line, fmt::format("*{} inside *INSTANCE: hexdual reads the mesh of a part (*PART)", k.name));
  }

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
      if (placement_line == 0 && values.size() == 3) {
        translation_ = Vec3(values[0], values[1], values[2]);
      } else if (placement_line == 1 && values.size() == 7) {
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
    refuse_inside_instance(k);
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
    refuse_inside_instance(k);
    if (!in_mesh_numbering()) {
      return read_data([&](std::string_view, std::size_t) { ++report_.skipped["abaqus elements at assembly level"]; });
    }
    const ElementKind kind = is_brick(type) ? ElementKind::brick : is_quad(type) ? ElementKind::quad : ElementKind::other;
    const std::optional<std::size_t> nodes = kind == ElementKind::brick ? std::optional<std::size_t>(8)
                                             : kind == ElementKind::quad ? std::optional<std::size_t>(4)
                                                                         : solid_nodes(type);
    NamedSet* set = set_named_on(k, "ELSET", element_sets_);
    // An element's numbers may go on over several lines, until it has all its nodes, when the type says how
    // many; an element of another type (15 nodes at most) is one line.
    std::vector<std::uint64_t> record;
    std::size_t record_line = 0;
    std::optional<Keyword> next = read_data([&](std::string_view line, std::size_t at) {
      if (record.empty()) record_line = at;
      for (std::string_view field : fields(line)) {
        if (field.empty()) fail(at, "an empty field in an element's node list");
        record.push_back(positive_integer(field, at, record.empty() ? "element number" : "node number"));
      }
      const bool complete = !nodes || record.size() >= *nodes + 1;
      if (!complete) return;
      if (nodes && record.size() > *nodes + 1)
        fail(record_line, fmt::format("element {} of type {} lists {} nodes, not {}", record[0], type, record.size() - 1, *nodes));
      add_element(record, kind, type, record_line);
      if (kind == ElementKind::brick) brick_types_.insert(type);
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
    Set& set = table.define(*name, k.line, Namespace::part, definitions_++);
    set.of_nodes = &table == &node_sets_;
    set.on_element_line = !set.of_nodes;
    return &set;
  }

  std::optional<Keyword> read_set(const Keyword& k, SetTable<NamedSet>& table, const char* kind) {
    const char* parameter = &table == &node_sets_ ? "NSET" : "ELSET";
    const std::string* name = k.find(parameter);
    if (name == nullptr || name->empty()) fail(k.line, fmt::format("*{} without {}=", parameter, parameter));
    // At assembly level the numbers of a set without INSTANCE= are assembly-level entities (reference
    // points); the sets it names may still be the instance's.
    const bool own_numbering = in_mesh_numbering() || k.find("INSTANCE") != nullptr;
    const Namespace space = in_mesh_numbering() ? Namespace::part : Namespace::assembly;
    NamedSet& set = table.define(*name, k.line, space, definitions_++);
    set.of_nodes = &table == &node_sets_;
    if (k.find("INTERNAL") != nullptr) set.gives_labels = false;
    if (const std::string* elements = k.find("ELSET"); set.of_nodes && elements != nullptr) set.nodes_of_elements = *elements;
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
        const std::uint64_t count = (last - first) / step + 1;
        spend(count, at);
        if (!own_numbering) {
          report_.skipped["abaqus set entries at assembly level"] += count;
          return;
        }
        for (std::uint64_t i = 0; i < count; ++i) set.members.push_back(first + i * step);
        return;
      }
      for (std::string_view field : f) {
        if (field.empty()) continue;
        if ((field.front() >= '0' && field.front() <= '9') || field.front() == '+') {
          const std::uint64_t n = positive_integer(field, at, "number");
          if (own_numbering) set.members.push_back(n);
          else ++report_.skipped["abaqus set entries at assembly level"];
          continue;
        }
        // "Part-1-1.3": entity 3 of the (one) instance.
        if (const std::size_t dot = field.rfind('.'); dot != std::string_view::npos && dot + 1 < field.size() &&
            std::all_of(field.begin() + static_cast<std::ptrdiff_t>(dot) + 1, field.end(), [](char c) { return c >= '0' && c <= '9'; })) {
          set.members.push_back(positive_integer(field.substr(dot + 1), at, "number"));
          continue;
        }
        // With INSTANCE=, a name is the instance's (the part's) set.
        const bool of_instance = k.find("INSTANCE") != nullptr;
        const NamedSet* other = table.find(field, of_instance ? Namespace::part : space, of_instance);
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
    const Namespace space = in_mesh_numbering() ? Namespace::part : Namespace::assembly;
    Surface& surface = surfaces_.define(*name, k.line, space, definitions_++);
    if (k.find("INTERNAL") != nullptr) surface.gives_labels = false;
    return read_data([&](std::string_view line, std::size_t at) {
      const auto& f = fields(line);
      const std::string side = f.size() >= 2 ? upper(f[1]) : std::string();
      if (side.size() >= 2 && side[0] == 'S' && std::all_of(side.begin() + 1, side.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
          (side.size() != 2 || side[1] < '1' || side[1] > '6'))
        fail(at, fmt::format("{} is no side of an element (bricks have S1 to S6)", side));
      if (side.size() != 2 || side[0] != 'S' || side[1] < '1' || side[1] > '6') {
        ++report_.skipped["abaqus surface lines without a brick side S1-S6"];
        return;
      }
      if (f[0].empty()) fail(at, "a surface line names an element or an element set first");
      SurfaceEntry entry;
      entry.side = side[1] - '1';
      entry.line = at;
      if (!f[0].empty() && f[0].front() >= '0' && f[0].front() <= '9') {
        entry.elements.push_back(positive_integer(f[0], at, "element number"));
      } else {
        const NamedSet* set = element_sets_.find(f[0], space);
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
    add_nodes_of_element_sets(element_index);

    // Element sets label hexes and, through their quad elements, faces; surfaces label faces; node sets
    // label vertices. Element sets and surfaces are numbered together, node sets apart.
    const std::vector<std::vector<Member>> element_members = resolve(element_sets_, "element set", [&](std::uint64_t n) {
      const std::uint32_t e = element_index.find(n);
      return e == TagMap::none ? Member{} : Member{true, element_hex_[e], element_quad_[e]};
    });
    const std::vector<std::vector<Member>> node_members = resolve(node_sets_, "node set", [&](std::uint64_t n) {
      const std::uint32_t v = node_index.find(n);
      return Member{v != TagMap::none, v, TagMap::none};
    });
    const std::vector<std::vector<FaceOf>> surface_faces = faces_of_surfaces(source.hexes, element_index);
    std::vector<LabelSource> sources;
    for (std::size_t s = 0; s < element_sets_.sets().size(); ++s)
      sources.push_back(source_of(element_sets_.sets()[s], element_members[s].size()));
    for (std::size_t s = 0; s < surfaces_.sets().size(); ++s)
      sources.push_back(source_of(surfaces_.sets()[s], surface_faces[s].size()));
    std::vector<LabelSource> node_sources;
    for (std::size_t s = 0; s < node_sets_.sets().size(); ++s)
      node_sources.push_back(source_of(node_sets_.sets()[s], node_members[s].size()));
    // First each entity gets the source that wins it (as its index + 1), then the winners are numbered.
    source.hex_labels = labels_by_priority(element_members, sources, &Member::hex, source.hexes.size(), "hexes");
    source.point_labels = labels_by_priority(node_members, node_sources, &Member::hex, source.points.size(), "vertices");
    std::vector<FaceCandidate> faces;
    std::vector<char> quad_used(quads.size(), 0);
    for (std::size_t s = 0; s < element_members.size(); ++s)
      for (const Member& m : element_members[s]) {
        if (m.quad == TagMap::none) continue;
        quad_used[m.quad] = 1;
        faces.push_back({s, quads[m.quad], quad_numbers_[m.quad]});
      }
    const std::size_t first_surface = element_sets_.sets().size();
    for (std::size_t s = 0; s < surface_faces.size(); ++s)
      for (const FaceOf& f : surface_faces[s]) faces.push_back({first_surface + s, f.corners, f.element});
    const auto unused = static_cast<std::size_t>(std::count(quad_used.begin(), quad_used.end(), 0));
    if (unused > 0) report_.skipped["abaqus quad elements in no element set"] += unused;
    give_face_labels(faces, sources, source);
    const std::vector<int> element_labels = number_winners(sources, {&source.hex_labels, &source.face_labels});
    const std::vector<int> node_labels = number_winners(node_sources, {&source.point_labels});
    report_.format = "abaqus";
    report_.vertex_numbers_are_ids = report_.hex_numbers_are_ids = true;
    if (brick_types_.size() == 1) report_.hex_element_type = *brick_types_.begin();
    if (brick_types_.size() > 1) {
      std::string types;
      for (const std::string& t : brick_types_) types += (types.empty() ? "" : ", ") + t;
      warn("abaqus-brick-types", fmt::format("the bricks are of {} element types ({}): hexdual keeps one type for all, "
                                             "and writes them as C3D8", brick_types_.size(), types));
    }
    source.point_numbers = {"node", 0, std::move(nodes_)};
    source.hex_numbers = {"element", 0, std::move(hex_numbers_)};
    source.face_numbers.noun = "element";
    ReadResult result = detail::build_read_result(std::move(source), std::move(report_), sources_.front());
    name_labels(result, sources, element_labels, node_sources, node_labels);
    return result;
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

  // A set or surface as a source of labels. Where several label one entity, the one that comes last in
  // priority order wins: the smallest, and of equal ones the later in the file; before any other come
  // gmsh's sets of its elementary entities (Volume1, Surface2...), which yield to its physical groups.
  struct LabelSource {
    std::string kind;  // "element set", "surface", "node set"
    std::string name;
    std::size_t order;
    std::size_t size;  // what it labels
    bool yields;
  };

  template <class Set>
  static LabelSource source_of(const Set& set, std::size_t size) {
    const char* kind = std::is_same_v<Set, Surface> ? "surface" : "element set";
    bool yields = false;
    if constexpr (std::is_same_v<Set, NamedSet>) {
      kind = set.of_nodes ? "node set" : "element set";
      yields = set.on_element_line && is_gmsh_entity_name(set.name);
    }
    return {kind, set.name, set.order, set.gives_labels ? size : 0, yields};
  }

  static bool is_gmsh_entity_name(const std::string& name) {
    const std::string key = upper(name);
    for (std::string_view entity : {"POINT", "LINE", "SURFACE", "VOLUME"})
      if (key.size() > entity.size() && key.starts_with(entity) &&
          std::all_of(key.begin() + static_cast<std::ptrdiff_t>(entity.size()), key.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return true;
    return false;
  }

  // The sources' indices from the first to the last in priority (see LabelSource).
  static std::vector<std::size_t> priority_order(const std::vector<LabelSource>& sources) {
    std::vector<std::size_t> order(sources.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const LabelSource& x = sources[a];
      const LabelSource& y = sources[b];
      if (x.yields != y.yields) return x.yields;
      if (x.size != y.size) return x.size > y.size;
      return x.order < y.order;
    });
    return order;
  }

  // Each set's members that label something (none for a set that gives no labels), with a warning for
  // numbers the file does not define.
  template <class Resolve>
  std::vector<std::vector<Member>> resolve(const SetTable<NamedSet>& table, const char* kind, Resolve resolve_number) {
    std::vector<std::vector<Member>> members(table.sets().size());
    for (std::size_t s = 0; s < table.sets().size(); ++s) {
      const NamedSet& set = table.sets()[s];
      if (!set.gives_labels) continue;
      std::vector<std::uint64_t> missing;
      for (std::uint64_t n : set.members) {
        const Member m = resolve_number(n);
        if (!m.defined) missing.push_back(n);
        else if (m.hex != TagMap::none || m.quad != TagMap::none) members[s].push_back(m);
      }
      warn_missing(fmt::format("{} {} ({})", kind, set.name, where(set.line)), missing);
    }
    return members;
  }

  void warn_missing(const std::string& what, const std::vector<std::uint64_t>& missing) {
    if (missing.empty()) return;
    std::string numbers;
    for (std::size_t i = 0; i < std::min<std::size_t>(missing.size(), 5); ++i) numbers += (i ? ", " : "") + std::to_string(missing[i]);
    if (missing.size() > 5) numbers += ", ...";
    warn("abaqus-set-member-missing", fmt::format("{} lists {} numbers that the file does not define ({}); they were "
                                                  "left out", what, missing.size(), numbers));
  }

  // A node set given as ELSET= (the nodes of an element set) gets those nodes.
  void add_nodes_of_element_sets(const TagMap& element_index) {
    for (NamedSet& set : node_sets_.sets()) {
      if (set.nodes_of_elements.empty()) continue;
      const NamedSet* elements = element_sets_.find(set.nodes_of_elements, set.space);
      if (elements == nullptr) fail(set.line, fmt::format("'{}' is no element set", printable(set.nodes_of_elements)));
      spend(8 * std::uint64_t{elements->members.size()}, set.line);
      for (std::uint64_t n : elements->members) {
        const std::uint32_t e = element_index.find(n);
        if (e == TagMap::none) continue;
        if (element_hex_[e] != TagMap::none) {
          const auto& corners = hex_nodes_[element_hex_[e]];
          set.members.insert(set.members.end(), corners.begin(), corners.end());
        } else if (element_quad_[e] != TagMap::none) {
          const auto& corners = quad_nodes_[element_quad_[e]];
          set.members.insert(set.members.end(), corners.begin(), corners.end());
        } else {
          ++report_.skipped["abaqus node sets of elements other than bricks and quads"];
        }
      }
    }
  }

  // The label of each source (0 for those that label nothing): LABEL_n gives n, the others the smallest
  // labels not so given, in file order.
  static std::vector<int> number_in_order(const std::vector<LabelSource>& sources) {
    std::vector<int> label(sources.size(), 0);
    std::vector<int> taken;
    for (std::size_t s = 0; s < sources.size(); ++s)
      if (const std::optional<int> n = label_in_name(sources[s].name); n && sources[s].size > 0) {
        label[s] = *n;
        taken.push_back(*n);
      }
    std::sort(taken.begin(), taken.end());
    std::vector<std::size_t> by_order(sources.size());
    std::iota(by_order.begin(), by_order.end(), 0);
    std::sort(by_order.begin(), by_order.end(), [&](std::size_t a, std::size_t b) { return sources[a].order < sources[b].order; });
    int next = 1;
    for (std::size_t s : by_order) {
      if (sources[s].size == 0 || label[s] != 0) continue;
      while (std::binary_search(taken.begin(), taken.end(), next)) ++next;
      label[s] = next++;
    }
    return label;
  }

  // Numbers the sources that won some entity (in `winners`' arrays each entity has its winner's index + 1)
  // and puts the numbers in those arrays; returns each source's number (0: it won nothing).
  static std::vector<int> number_winners(std::vector<LabelSource> sources, std::initializer_list<std::vector<int>*> winners) {
    std::vector<char> won(sources.size(), 0);
    for (const std::vector<int>* labels : winners)
      for (int l : *labels)
        if (l > 0) won[static_cast<std::size_t>(l - 1)] = 1;
    for (std::size_t s = 0; s < sources.size(); ++s)
      if (!won[s]) sources[s].size = 0;
    const std::vector<int> number = number_in_order(sources);
    for (std::vector<int>* labels : winners)
      for (int& l : *labels)
        if (l > 0) l = number[static_cast<std::size_t>(l - 1)];
    return number;
  }


  // A label per entity (`field` of each member: its hex or vertex), the one of the source last in priority;
  // empty when no set labels any.
  std::vector<int> labels_by_priority(const std::vector<std::vector<Member>>& members, const std::vector<LabelSource>& sources,
                                      std::uint32_t Member::*field, std::size_t count, const char* what) {
    std::vector<int> labels;
    std::vector<std::size_t> giver;  // by entity: the source whose label it has
    std::vector<char> in_several;
    std::string example;
    for (std::size_t s : priority_order(sources)) {
      if (s >= members.size()) continue;  // a surface
      for (const Member& m : members[s]) {
        const std::uint32_t i = m.*field;
        if (i == TagMap::none) continue;
        if (labels.empty()) {
          labels.assign(count, 0);
          giver.assign(count, 0);
          in_several.assign(count, 0);
        }
        if (labels[i] != 0 && !sources[giver[i]].yields) {
          in_several[i] = 1;
          if (example.empty()) example = fmt::format("{} and {}", sources[giver[i]].name, sources[s].name);
        }
        labels[i] = static_cast<int>(s) + 1;
        giver[i] = s;
      }
    }
    warn_overlap(what, in_several, example);
    warn_shadowed(members, sources, labels, field, what);
    return labels;
  }

  // A set all of whose members kept another set's label is no label of the mesh: no file written from it
  // will hold the set (a *SOLID SECTION or *STEP naming it would then miss it). gmsh's entity sets, which
  // yield on purpose, are not named.
  void warn_shadowed(const std::vector<std::vector<Member>>& members, const std::vector<LabelSource>& sources,
                     const std::vector<int>& labels, std::uint32_t Member::*field, const char* what) {
    std::vector<std::string> shadowed;
    for (std::size_t s = 0; s < sources.size() && s < members.size(); ++s) {
      if (sources[s].yields) continue;
      bool any = false, won = false;
      for (const Member& m : members[s]) {
        if (m.*field == TagMap::none) continue;
        any = true;
        won = won || labels[m.*field] == static_cast<int>(s) + 1;
      }
      if (any && !won) shadowed.push_back(sources[s].name);
    }
    warn_shadowed(shadowed, what);
  }

  void warn_shadowed(const std::vector<std::string>& shadowed, const char* what) {
    if (shadowed.empty()) return;
    warn("abaqus-overlapping-sets",
         fmt::format("{} {}: each of {} {} kept the label of a smaller set (or a later one as large), so no file "
                     "written from this mesh holds {}", shadowed.size() == 1 ? "set" : "sets", fmt::join(shadowed, ", "),
                     shadowed.size() == 1 ? "its" : "their", what, shadowed.size() == 1 ? "it" : "them"));
  }

  // `example`: "A and B", two of the sets an entity is in.
  void warn_overlap(const char* what, const std::vector<char>& in_several, const std::string& example) {
    const auto count = std::count(in_several.begin(), in_several.end(), 1);
    if (count == 1)
      warn("abaqus-overlapping-sets", fmt::format("1 of the {} is in several labelled sets ({}); it kept the label of "
                                                  "the smallest set (of equal ones the later; gmsh's entity sets yield "
                                                  "to its physical groups)", what, example));
    else if (count > 1)
      warn("abaqus-overlapping-sets", fmt::format("{} {} are in several labelled sets (one is in {}); each kept the "
                                                  "label of its smallest set (of equal ones the later; gmsh's entity "
                                                  "sets yield to its physical groups)", count, what, example));
  }

  // A face a surface gives: its corners, and the element it is a side of.
  struct FaceOf {
    std::array<std::uint32_t, 4> corners;
    std::uint64_t element;
  };

  std::vector<std::vector<FaceOf>> faces_of_surfaces(const std::vector<std::array<std::uint32_t, 8>>& hexes, const TagMap& element_index) {
    const std::vector<Surface>& surfaces = surfaces_.sets();
    std::vector<std::vector<FaceOf>> faces(surfaces.size());
    for (std::size_t s = 0; s < surfaces.size(); ++s) {
      if (!surfaces[s].gives_labels) continue;
      std::vector<std::uint64_t> missing;
      for (const SurfaceEntry& entry : surfaces[s].entries)
        for (std::uint64_t n : entry.elements) {
          const std::uint32_t e = element_index.find(n);
          if (e == TagMap::none) {
            missing.push_back(n);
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
          faces[s].push_back({face, n});
        }
      warn_missing(fmt::format("surface {} ({})", surfaces[s].name, where(surfaces[s].line)), missing);
    }
    return faces;
  }

  // A face some source labels: the source (an element set, or a surface after them), the corners, and the
  // element it is or is a side of, for findings.
  struct FaceCandidate {
    std::size_t source;
    std::array<std::uint32_t, 4> corners;
    std::uint64_t element;
  };

  // Gives each face one label, the one of its source last in priority, and lists the faces for the builder.
  void give_face_labels(const std::vector<FaceCandidate>& candidates, const std::vector<LabelSource>& sources,
                        HexMeshSource& source) {
    std::vector<std::size_t> rank(sources.size());
    const std::vector<std::size_t> order = priority_order(sources);
    for (std::size_t i = 0; i < order.size(); ++i) rank[order[i]] = i;
    std::vector<std::size_t> by_rank(candidates.size());
    std::iota(by_rank.begin(), by_rank.end(), 0);
    std::stable_sort(by_rank.begin(), by_rank.end(), [&](std::size_t a, std::size_t b) {
      return rank[candidates[a].source] < rank[candidates[b].source];
    });
    std::map<std::array<std::uint32_t, 4>, std::size_t> position;  // by sorted corners
    std::vector<char> in_several;
    std::vector<std::size_t> giver;  // by face: the source whose label it has
    std::string example;
    for (std::size_t i : by_rank) {
      const FaceCandidate& c = candidates[i];
      std::array<std::uint32_t, 4> key = c.corners;
      std::sort(key.begin(), key.end());
      const auto [it, fresh] = position.try_emplace(key, source.faces.size());
      const int label = static_cast<int>(c.source) + 1;
      if (fresh) {
        source.faces.push_back(c.corners);
        source.face_labels.push_back(label);
        source.face_numbers.numbers.push_back(c.element);
        in_several.push_back(0);
        giver.push_back(c.source);
      } else if (giver[it->second] != c.source) {
        if (!sources[giver[it->second]].yields) {
          in_several[it->second] = 1;
          if (example.empty()) example = fmt::format("{} and {}", sources[giver[it->second]].name, sources[c.source].name);
        }
        source.face_labels[it->second] = label;
        giver[it->second] = c.source;
      }
    }
    warn_overlap("faces", in_several, example);
    std::vector<char> gives(sources.size(), 0), won(sources.size(), 0);
    for (const FaceCandidate& c : candidates) gives[c.source] = 1;
    for (std::size_t s : giver) won[s] = 1;
    std::vector<std::string> shadowed;
    for (std::size_t s = 0; s < sources.size(); ++s)
      if (gives[s] && !won[s] && !sources[s].yields) shadowed.push_back(sources[s].name);
    warn_shadowed(shadowed, "faces");
  }

  // named_labels: each named source whose label some entity of the built mesh kept, with what it labels.
  void name_labels(ReadResult& result, const std::vector<LabelSource>& sources, const std::vector<int>& labels,
                   const std::vector<LabelSource>& node_sources, const std::vector<int>& node_labels) const {
    const HexMesh& mesh = result.mesh;
    std::set<int> on_hexes, on_quads, on_vertices;
    for (HexHandle h : mesh.topology().hexes()) on_hexes.insert(mesh.hex_label(h));
    for (QuadHandle q : mesh.topology().quads()) on_quads.insert(mesh.quad_label(q));
    for (VertexHandle v : mesh.topology().vertices()) on_vertices.insert(mesh.vertex_label(v));
    const auto name = [&](const LabelSource& s, int label, const std::vector<std::string>& targets) {
      if (label == 0 || label_in_name(s.name) || targets.empty()) return;
      std::string what;
      for (const std::string& t : targets) what += (what.empty() ? "" : ", ") + t;
      result.report.named_labels[fmt::format("{} {} ({})", s.kind, s.name, what)] = label;
      for (const std::string& t : targets) {
        LabelNames& names = result.report.label_names;
        (t == "hexes" ? names.hexes : t == "quads" ? names.quads : names.vertices)[label] = s.name;
      }
    };
    for (std::size_t s = 0; s < sources.size(); ++s) {
      std::vector<std::string> targets;
      if (sources[s].kind == "element set" && on_hexes.count(labels[s]) != 0) targets.emplace_back("hexes");
      if (on_quads.count(labels[s]) != 0) targets.emplace_back("quads");
      name(sources[s], labels[s], targets);
    }
    for (std::size_t s = 0; s < node_sources.size(); ++s)
      if (on_vertices.count(node_labels[s]) != 0) name(node_sources[s], node_labels[s], {"vertices"});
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
  std::size_t opened_ = 0;  // files opened by *INCLUDE and INPUT=
  std::size_t progress_step_;
  std::size_t reported_ = 0;  // position at the last progress report
  std::uint64_t entries_left_ = 8 * std::uint64_t{text_.size()} + 4096;  // see spend()
  std::vector<std::string_view> fields_;
  ReadReport report_;

  Scope scope_ = Scope::model;
  std::optional<std::pair<std::string, std::size_t>> part_;  // name and line
  std::size_t instance_line_ = 0;
  std::size_t definitions_ = 0;  // sets and surfaces defined so far
  Vec3 translation_ = Vec3::Zero();
  struct Rotation {
    Vec3 point = Vec3::Zero();
    Vec3 axis = Vec3::UnitZ();
    double angle = 0;  // radians
  } rotation_;

  bool mesh_keyword_seen_ = false;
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
  std::set<std::string> brick_types_;  // the element types of the bricks, e.g. {"C3D8R"}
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
  detail::write_abaqus_lists(out, detail::export_vertex_lists(mesh, "Abaqus .inp", options), options);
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
void write_numbers(fmt::memory_buffer& buffer, const std::vector<std::uint64_t>& numbers) {
  auto to = std::back_inserter(buffer);
  for (std::size_t i = 0; i < numbers.size(); ++i)
    fmt::format_to(to, "{}{}", numbers[i], i + 1 == numbers.size() ? "\n" : (i % 16 == 15 ? ",\n" : ", "));
}

// The numbers of the entities of each label other than 0.
std::map<int, std::vector<std::uint64_t>> numbers_by_label(const std::vector<int>& labels, const FileNumbers& numbers) {
  std::map<int, std::vector<std::uint64_t>> by_label;
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] != 0) by_label[labels[i]].push_back(numbers.number(i));
  return by_label;
}

// The name each label's set is written under: the name given (WriteOptions::label_names), bare when Abaqus
// can take it so (a letter, then letters, digits, '_' or '-') and else in double quotes (blanks and other
// signs), at most 80 characters; else LABEL_n, with a warning. A name is also refused when it is another
// label's (Abaqus names are case-blind) or has the form LABEL_m, which the reader takes for label m.
class SetNames {
 public:
  SetNames(const std::map<int, std::string>& given, const std::vector<int>& labels, std::string_view kind,
           const WriteOptions& options) {
    std::set<std::string> taken;
    for (const int label : labels) taken.insert(fmt::format("LABEL_{}", label));
    for (const int label : labels) {
      const auto name = given.find(label);
      if (name == given.end() || name_key(name->second) == fmt::format("LABEL_{}", label)) continue;
      const std::optional<std::string> written = written_form(name->second);
      const char* why = !written                          ? "Abaqus cannot hold it"
                        : label_in_name(name->second)     ? "it would read back as another label"
                        : !taken.insert(name_key(*written)).second ? "another set has it too (Abaqus names are case-blind)"
                                                           : nullptr;
      if (why == nullptr) {
        names_[label] = *written;
      } else if (options.warning) {
        options.warning(fmt::format("the {} labelled {} is named '{}', but {}: written as LABEL_{}", kind, label,
                                    name->second, why, label));
      }
    }
  }
  [[nodiscard]] std::string operator()(int label) const {
    const auto found = names_.find(label);
    return found != names_.end() ? found->second : fmt::format("LABEL_{}", label);
  }

 private:
  static std::optional<std::string> written_form(const std::string& name) {
    if (name.empty() || name.size() > 80) return std::nullopt;
    const auto bare = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; };
    if (std::isalpha(static_cast<unsigned char>(name[0])) && std::all_of(name.begin(), name.end(), bare)) return name;
    // In quotes: printable, and nothing the keyword line splits at or trims away.
    const auto quotable = [](char c) { return c >= ' ' && c <= '~' && c != '"' && c != ',' && c != '.'; };
    if (name.front() == ' ' || name.back() == ' ' || !std::all_of(name.begin(), name.end(), quotable)) return std::nullopt;
    return '"' + name + '"';
  }
  std::map<int, std::string> names_;
};

template <class Map>
std::vector<int> keys_of(const Map& map) {
  std::vector<int> keys;
  for (const auto& entry : map) keys.push_back(entry.first);
  return keys;
}

}  // namespace

void write_abaqus_lists(std::ostream& out, const HexMeshSource& lists, const WriteOptions& options) {
  const WriteProgress progress(options, lists.points.size() + lists.hexes.size());
  const std::vector<std::pair<std::size_t, int>> sides = faces_as_sides(lists);
  fmt::memory_buffer buffer;
  auto to = std::back_inserter(buffer);
  const auto node = [&](std::size_t i) { return lists.point_numbers.number(i); };
  const auto element = [&](std::size_t i) { return lists.hex_numbers.number(i); };
  fmt::format_to(to, "*HEADING\nhexdual: {} nodes, {} hexes\n*NODE\n", lists.points.size(), lists.hexes.size());
  for (std::size_t i = 0; i < lists.points.size(); ++i) {
    const Vec3& p = lists.points[i];
    fmt::format_to(to, "{}, {}, {}, {}\n", node(i), p.x(), p.y(), p.z());
    flush_buffer(out, buffer, flush_threshold);
    progress.item(i);
  }
  // The type the file gave all its bricks (C3D8R: reduced integration is the analyst's choice), else C3D8.
  const std::string type = upper(options.hex_element_type);
  fmt::format_to(to, "*ELEMENT, TYPE={}\n", is_brick(type) ? type : std::string("C3D8"));
  for (std::size_t i = 0; i < lists.hexes.size(); ++i) {
    const auto& h = lists.hexes[i];
    fmt::format_to(to, "{}, {}, {}, {}, {}, {}, {}, {}, {}\n", element(i), node(h[0]), node(h[1]), node(h[2]),
                   node(h[3]), node(h[4]), node(h[5]), node(h[6]), node(h[7]));
    flush_buffer(out, buffer, flush_threshold);
    progress.item(lists.points.size() + i);
  }
  const auto node_sets = numbers_by_label(lists.point_labels, lists.point_numbers);
  const SetNames node_set_names(options.label_names.vertices, keys_of(node_sets), "node set", options);
  for (const auto& [label, nodes] : node_sets) {
    fmt::format_to(to, "*NSET, NSET={}\n", node_set_names(label));
    write_numbers(buffer, nodes);
  }
  const auto element_sets = numbers_by_label(lists.hex_labels, lists.hex_numbers);
  const SetNames element_set_names(options.label_names.hexes, keys_of(element_sets), "element set", options);
  for (const auto& [label, hexes] : element_sets) {
    fmt::format_to(to, "*ELSET, ELSET={}\n", element_set_names(label));
    write_numbers(buffer, hexes);
  }
  std::map<int, std::vector<std::size_t>> faces_by_label;
  for (std::size_t f = 0; f < lists.faces.size(); ++f) faces_by_label[lists.face_labels[f]].push_back(f);
  const SetNames surface_names(options.label_names.quads, keys_of(faces_by_label), "surface", options);
  for (const auto& [label, faces] : faces_by_label) {
    fmt::format_to(to, "*SURFACE, TYPE=ELEMENT, NAME={}\n", surface_names(label));
    for (std::size_t f : faces) fmt::format_to(to, "{}, S{}\n", element(sides[f].first), sides[f].second + 1);
    flush_buffer(out, buffer, flush_threshold);
  }
  flush_buffer(out, buffer);
  progress.finish();
}

}  // namespace detail

}  // namespace hexdual
