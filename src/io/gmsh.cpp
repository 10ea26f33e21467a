#include "hexdual/io/gmsh.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "tag_map.h"
#include "text_cursor.h"
#include "vertex_lists.h"

namespace hexdual {

namespace {

using detail::TextCursor;

constexpr int gmsh_quad = 3;
constexpr int gmsh_hexahedron = 5;

struct ElementType {
  int type;
  int nodes;
  const char* name;
};

constexpr std::array<ElementType, 34> element_types{{
    {1, 2, "line"},        {2, 3, "triangle"},    {3, 4, "quad"},        {4, 4, "tetra"},
    {5, 8, "hexahedron"},  {6, 6, "prism"},       {7, 5, "pyramid"},     {8, 3, "line3"},
    {9, 6, "triangle6"},   {10, 9, "quad9"},      {11, 10, "tetra10"},   {12, 27, "hexahedron27"},
    {13, 18, "prism18"},   {14, 14, "pyramid14"}, {15, 1, "point"},      {16, 8, "quad8"},
    {17, 20, "hexahedron20"}, {18, 15, "prism15"}, {19, 13, "pyramid13"}, {20, 9, "triangle9"},
    {21, 10, "triangle10"}, {22, 12, "triangle12"}, {23, 15, "triangle15"}, {24, 15, "triangle15i"},
    {25, 21, "triangle21"}, {26, 4, "line4"},      {27, 5, "line5"},      {28, 6, "line6"},
    {29, 20, "tetra20"},   {30, 35, "tetra35"},   {31, 56, "tetra56"},   {36, 16, "quad16"},
    {92, 64, "hexahedron64"}, {93, 125, "hexahedron125"},
}};

const ElementType* find_element_type(int type) {
  for (const ElementType& known : element_types)
    if (known.type == type) return &known;
  return nullptr;
}

using detail::TagMap;

class GmshReader {
 public:
  GmshReader(std::string_view text, const std::string& source, const ReadOptions& options)
      : cursor_(text, source, options) {
    source_.point_numbers = {"node", 0, {}};
    source_.hex_numbers = {"element", 0, {}};
    source_.face_numbers = {"element", 0, {}};
  }

  ReadResult read() {
    while (true) {
      const std::string_view section = cursor_.next_token();
      if (section.empty()) break;
      if (section.front() != '$')
        cursor_.fail("expected a $Section, found '" + TextCursor::printable(section) + "'");
      read_section(section.substr(1));
    }
    if (!format_seen_) cursor_.fail("no $MeshFormat section: not a Gmsh .msh file");
    if (!nodes_seen_) cursor_.fail("no $Nodes section");
    cursor_.finish_progress();
    return finish();
  }

 private:
  void read_section(std::string_view name) {
    if (!format_seen_ && name != "MeshFormat")
      cursor_.fail("the file must start with $MeshFormat, found $" + TextCursor::printable(name));
    if (name == "MeshFormat") read_format();
    else if (name == "PhysicalNames") read_physical_names();
    else if (name == "Entities") read_entities();
    else if (name == "PartitionedEntities") read_partitioned_entities();
    else if (name == "NodeData" && nodes_seen_) read_node_data();
    else if (name == "Nodes") read_nodes();
    else if (name == "Elements") read_elements();
    else return skip_section(name);
    expect_end(name);
  }

  void expect_end(std::string_view name) {
    const std::string end = "$End" + std::string(name);
    const std::string_view token = cursor_.expect_token(end);
    if (token != end) cursor_.fail("expected " + end + ", found '" + TextCursor::printable(token) + "'");
  }

  void skip_section(std::string_view name) {
    const std::string end = "$End" + std::string(name);
    const std::size_t start_line = cursor_.line();
    while (true) {
      const std::string_view token = cursor_.next_token();
      if (token.empty()) cursor_.fail_at(start_line, "$" + TextCursor::printable(name) + " has no " + end);
      if (token == end) break;
    }
    report_.skipped["gmsh section $" + std::string(name)] += 1;
  }

  void read_format() {
    if (format_seen_) cursor_.fail("a second $MeshFormat");
    format_seen_ = true;
    const std::string_view version = cursor_.expect_token("the format version");
    const int binary = cursor_.read_integer<int>("the file type (0 ASCII, 1 binary)");
    cursor_.read_integer<int>("the data size");
    if (!version.starts_with("4.1"))
      cursor_.fail("Gmsh format version " + TextCursor::printable(version) +
                   " is not supported: only 4.1 ASCII is (save with gmsh -format msh41)");
    if (binary != 0) cursor_.fail("binary Gmsh files are not supported: save as ASCII .msh 4.1 (gmsh -format msh41, Mesh.Binary = 0)");
  }

  // ---- $PhysicalNames: `dim tag "name"` a line; volume and surface names name the labels they give --
  void read_physical_names() {
    const std::size_t count = cursor_.read_count("the number of physical names", 6);
    for (std::size_t i = 0; i < count; ++i) {
      const int dim = cursor_.read_integer<int>("a physical group's dimension");
      const int tag = cursor_.read_integer<int>("a physical tag");
      if (dim < 0 || dim > 3) cursor_.fail(fmt::format("physical group {} has dimension {}: it must be 0 to 3", tag, dim));
      const std::size_t line = cursor_.line();
      // As Gmsh reads it: the text between the first double quote and the next (or the line's end); what
      // follows is ignored.
      const std::string_view rest = cursor_.rest_of_line();
      const std::size_t open = rest.find('"');
      if (open == std::string_view::npos)
        cursor_.fail_at(line, fmt::format("the name of physical group {} must be in double quotes, found '{}'", tag,
                                          TextCursor::printable(trimmed(rest))));
      const std::size_t close = rest.find('"', open + 1);
      const std::string_view name = close == std::string_view::npos ? trimmed(rest.substr(open + 1))
                                                                     : rest.substr(open + 1, close - open - 1);
      if (!name.empty()) physical_names_[{dim, tag}] = std::string(name);
    }
  }

  static std::string_view trimmed(std::string_view text) {
    const auto blank = [](char c) { return c == ' ' || c == '\t'; };
    while (!text.empty() && blank(text.front())) text.remove_prefix(1);
    while (!text.empty() && blank(text.back())) text.remove_suffix(1);
    return text;
  }

  // Names the labels some volume's hexes or some surface's quads took; names of points, curves and
  // groups on no entity name nothing kept.
  void name_labels() {
    std::set<int> volume_labels, surface_labels;
    for (const auto& [entity, label] : volume_physical_) volume_labels.insert(label);
    for (const auto& [entity, label] : surface_physical_) surface_labels.insert(label);
    std::size_t unused = 0;
    for (const auto& [group, name] : physical_names_) {
      const auto [dim, tag] = group;
      const bool volume = dim == 3 && volume_labels.contains(tag);
      const bool surface = dim == 2 && surface_labels.contains(tag);
      if (tag == 0 || (!volume && !surface)) {
        ++unused;
        continue;
      }
      const char* kind = volume ? "volume" : "surface";
      const char* what = volume ? "hexes" : "quads";
      std::string key = fmt::format("physical {} {} ({})", kind, name, what);
      if (report_.named_labels.contains(key)) key = fmt::format("physical {} {} (tag {}, {})", kind, name, tag, what);
      report_.named_labels[key] = tag;
      (volume ? report_.label_names.hexes : report_.label_names.quads)[tag] = name;
    }
    if (unused > 0) report_.skipped["gmsh physical names of no volume or surface"] += unused;
  }

  // ---- $Entities: physical tags of volumes label their hexes, of surfaces their quads --------------------
  void read_entities() {
    std::array<std::size_t, 4> counts;
    for (auto& count : counts) count = cursor_.read_count("an entity count", 8);
    for (int dim = 0; dim < 4; ++dim)
      for (std::size_t i = 0; i < counts[dim]; ++i) read_entity(dim);
  }

  // A partitioned file (gmsh -part N) gives every piece of an entity a new tag, with its parent and its
  // partitions before the same fields as $Entities; the element blocks refer to those tags.
  void read_partitioned_entities() {
    cursor_.read_count("the number of partitions", 1);
    const std::size_t ghosts = cursor_.read_count("the number of ghost entities", 4);
    for (std::size_t i = 0; i < ghosts; ++i) {
      cursor_.read_integer<std::int64_t>("a ghost entity tag");
      cursor_.read_integer<std::int64_t>("a ghost entity's partition");
    }
    std::array<std::size_t, 4> counts;
    for (auto& count : counts) count = cursor_.read_count("an entity count", 8);
    for (int dim = 0; dim < 4; ++dim)
      for (std::size_t i = 0; i < counts[dim]; ++i) read_entity(dim, true);
  }

  void read_entity(int dim, bool partitioned = false) {
    const auto tag = cursor_.read_integer<std::int64_t>("an entity tag");
    int parent_dim = dim;
    if (partitioned) {
      parent_dim = cursor_.read_integer<int>("the parent entity's dimension");
      cursor_.read_integer<std::int64_t>("the parent entity's tag");
      const std::size_t partitions = cursor_.read_count("the number of partitions of the entity", 2);
      for (std::size_t k = 0; k < partitions; ++k) cursor_.read_integer<std::int64_t>("a partition tag");
    }
    for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) cursor_.read_double("an entity bounding box coordinate");
    const std::size_t physicals = cursor_.read_count("the number of physical tags", 2);
    int first_physical = 0;
    for (std::size_t k = 0; k < physicals; ++k) {
      const int physical = cursor_.read_integer<int>("a physical tag");
      if (k == 0) first_physical = physical;
    }
    // A piece of a partition's interface is a surface whose parent is a volume: it carries the volume's
    // physical tags, which do not label its quads.
    if (dim == 2 && parent_dim == 3) first_physical = 0;
    else if (physicals > 1 && (dim == 2 || dim == 3))
      report_.skipped[dim == 3 ? "gmsh physical tags after the first of a volume (its hexes take the first)"
                               : "gmsh physical tags after the first of a surface (its quads take the first)"] +=
          physicals - 1;
    if (dim > 0) {
      const std::size_t bounding = cursor_.read_count("the number of bounding entities", 2);
      for (std::size_t k = 0; k < bounding; ++k) cursor_.read_integer<std::int64_t>("a bounding entity tag");
    }
    if (dim == 3) volume_physical_[tag] = first_physical;
    if (dim == 2) surface_physical_[tag] = first_physical;
  }

  // ---- $NodeData: a view named "label" holds vertex labels (what the writer below writes) -------------
  void read_node_data() {
    const std::size_t strings = cursor_.read_count("the number of string tags", 2);
    cursor_.rest_of_line();
    std::string name;
    for (std::size_t i = 0; i < strings; ++i) {
      const std::string_view line = cursor_.rest_of_line();
      const std::size_t first = line.find_first_not_of(" \t");
      if (i == 0 && first != std::string_view::npos)
        name = std::string(line.substr(first, line.find_last_not_of(" \t") + 1 - first));
    }
    const std::size_t reals = cursor_.read_count("the number of real tags", 2);
    for (std::size_t i = 0; i < reals; ++i) cursor_.read_double("a real tag");
    const std::size_t integers = cursor_.read_count("the number of integer tags", 2);
    std::array<std::int64_t, 3> tags{0, 1, 0};  // time step, components, nodes
    for (std::size_t i = 0; i < integers; ++i) {
      const auto value = cursor_.read_integer<std::int64_t>("an integer tag");
      if (i < 3) tags[i] = value;
    }
    if (tags[1] < 1 || tags[2] < 0) cursor_.fail("$NodeData: bad component or node count");
    // The values as numbers; they are labels when the view is "label" with one component of whole numbers
    // (meshio writes them as 0.0, 1.0, ...).
    bool labels = name == "\"label\"" && tags[1] == 1;
    std::vector<int> read(labels ? source_.points.size() : 0, 0);
    for (std::int64_t i = 0; i < tags[2]; ++i) {
      const std::uint32_t index = read_node_reference();
      for (std::int64_t c = 0; c < tags[1]; ++c) {
        const double value = cursor_.read_double("a node data value");
        if (!labels) continue;
        if (value != std::floor(value) || value < -2147483648.0 || value > 2147483647.0) labels = false;
        else read[index] = static_cast<int>(value);
      }
    }
    if (labels) source_.point_labels = std::move(read);
    else ++report_.skipped[fmt::format("gmsh $NodeData {}", TextCursor::printable(name))];
  }

  // ---- $Nodes -------------------------------------------------------------------------------------------
  void read_nodes() {
    if (nodes_seen_) cursor_.fail("a second $Nodes section");
    nodes_seen_ = true;
    const std::size_t blocks = cursor_.read_count("the number of node blocks", 8);
    // The blocks' own counts say what is read. gmsh itself may declare more nodes in all than its blocks
    // hold (it counts nodes of a surface entity that the volume's block lists), so a total that differs is
    // a warning, and only what the file can hold is reserved.
    const auto total = cursor_.read_integer<std::uint64_t>("the number of nodes");
    cursor_.read_integer<std::uint64_t>("the smallest node tag");
    cursor_.read_integer<std::uint64_t>("the largest node tag");
    const std::size_t room = std::min<std::uint64_t>(total, cursor_.remaining_bytes() / 8);
    source_.points.reserve(room);
    source_.point_numbers.numbers.reserve(room);
    for (std::size_t b = 0; b < blocks; ++b) read_node_block();
    if (source_.points.size() != total) {
      Finding finding;
      finding.severity = Severity::warning;
      finding.code = "gmsh-node-count";
      finding.message = fmt::format("$Nodes declares {} nodes but its blocks hold {}; the blocks were read", total,
                                    source_.points.size());
      report_.findings.push_back(std::move(finding));
    }
    tag_map_.build(source_.point_numbers.numbers);
    if (tag_map_.has_duplicate()) cursor_.fail(fmt::format("node tag {} is used twice", tag_map_.duplicate()));
  }

  void read_node_block() {
    const int dim = cursor_.read_integer<int>("the entity dimension");
    cursor_.read_integer<std::int64_t>("the entity tag");
    const int parametric = cursor_.read_integer<int>("the parametric flag");
    const std::size_t count = cursor_.read_count("the number of nodes in the block", 8);
    if (dim < 0 || dim > 3) cursor_.fail(fmt::format("entity dimension {} is not 0..3", dim));
    if (parametric != 0 && parametric != 1) cursor_.fail("the parametric flag must be 0 or 1");
    for (std::size_t i = 0; i < count; ++i) {
      const auto tag = cursor_.read_integer<std::uint64_t>("a node tag");
      if (tag == 0) cursor_.fail("node tag 0: Gmsh tags start at 1");
      source_.point_numbers.numbers.push_back(tag);
    }
    const int parameters = parametric ? dim : 0;
    for (std::size_t i = 0; i < count; ++i) {
      const double x = cursor_.read_double("a node x coordinate");
      const double y = cursor_.read_double("a node y coordinate");
      const double z = cursor_.read_double("a node z coordinate");
      for (int k = 0; k < parameters; ++k) cursor_.read_double("a node parametric coordinate");
      source_.points.emplace_back(x, y, z);
    }
  }

  // ---- $Elements ----------------------------------------------------------------------------------------
  void read_elements() {
    if (!nodes_seen_) cursor_.fail("$Elements before $Nodes");
    if (elements_seen_) cursor_.fail("a second $Elements section");
    elements_seen_ = true;
    const std::size_t blocks = cursor_.read_count("the number of element blocks", 8);
    cursor_.read_count("the number of elements", 0);
    cursor_.read_integer<std::uint64_t>("the smallest element tag");
    cursor_.read_integer<std::uint64_t>("the largest element tag");
    for (std::size_t b = 0; b < blocks; ++b) read_element_block();
    warn_of_a_repeated_element_tag();
  }

  // Gmsh gives every element a tag of its own. Nothing in the file refers to an element by its tag, so a
  // tag that two kept elements (hexes, labelled quads) share does not stop the read; but the tags then cannot
  // name the hexes (`hex#N`) or be written back, so it is a warning.
  void warn_of_a_repeated_element_tag() {
    const auto increasing = [](const std::vector<std::uint64_t>& tags) {
      return std::adjacent_find(tags.begin(), tags.end(), std::greater_equal<>()) == tags.end();
    };
    const std::vector<std::uint64_t>& hexes = source_.hex_numbers.numbers;
    const std::vector<std::uint64_t>& quads = source_.face_numbers.numbers;
    if (increasing(hexes) && increasing(quads) &&
        (hexes.empty() || quads.empty() || hexes.back() < quads.front() || quads.back() < hexes.front()))
      return;  // the usual file: no sort needed
    std::vector<std::uint64_t> all = hexes;
    all.insert(all.end(), quads.begin(), quads.end());
    std::sort(all.begin(), all.end());
    const auto twice = std::adjacent_find(all.begin(), all.end());
    if (twice == all.end()) return;
    Finding finding;
    finding.severity = Severity::warning;
    finding.code = "gmsh-element-tag-repeated";
    // Hex numbers that repeat cannot be written again: they are no ids (one warning, not a second one
    // from whoever writes the mesh).
    std::vector<std::uint64_t> hex_tags = hexes;
    std::sort(hex_tags.begin(), hex_tags.end());
    hex_tags_repeat_ = std::adjacent_find(hex_tags.begin(), hex_tags.end()) != hex_tags.end();
    finding.message = fmt::format("element tag {} is given to more than one element{}", *twice,
                                  hex_tags_repeat_ ? ": a file written from this mesh numbers its elements 1, 2, ..." : "");
    finding.file_elements = {*twice};
    report_.findings.push_back(std::move(finding));
  }

  void read_element_block() {
    const int dim = cursor_.read_integer<int>("the entity dimension");
    const auto entity = cursor_.read_integer<std::int64_t>("the entity tag");
    const int type = cursor_.read_integer<int>("the element type");
    const ElementType* known = find_element_type(type);
    const std::size_t min_bytes = 2 * (known ? known->nodes + 1 : 1);
    const std::size_t count = cursor_.read_count("the number of elements in the block", min_bytes);
    if (type == gmsh_quad && dim == 2) return read_quads(entity, count);
    if (type != gmsh_hexahedron) return skip_elements(type, known, count);
    if (dim != 3) cursor_.fail(fmt::format("hexahedra in an entity of dimension {}", dim));
    const int label = physical_of(volume_physical_, entity);
    for (std::size_t i = 0; i < count; ++i) {
      source_.hex_numbers.numbers.push_back(read_element_tag());
      std::array<std::uint32_t, 8> corners;
      for (auto& corner : corners) corner = read_node_reference();
      source_.hexes.push_back(corners);
      source_.hex_labels.push_back(label);
    }
  }

  static int physical_of(const std::map<std::int64_t, int>& physicals, std::int64_t entity) {
    const auto physical = physicals.find(entity);
    return physical == physicals.end() ? 0 : physical->second;
  }

  // Quads on a surface in a physical group are labelled faces (a boundary condition, a named surface);
  // on a surface in none there is nothing to keep, and they are reported as skipped.
  void read_quads(std::int64_t entity, std::size_t count) {
    const int label = physical_of(surface_physical_, entity);
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint64_t tag = read_element_tag();
      std::array<std::uint32_t, 4> corners;
      for (auto& corner : corners) corner = read_node_reference();
      if (label == 0) continue;
      source_.faces.push_back(corners);
      source_.face_labels.push_back(label);
      source_.face_numbers.numbers.push_back(tag);
    }
    if (label == 0) report_.skipped[fmt::format("gmsh element type {} (quad)", gmsh_quad)] += count;
  }

  std::uint64_t read_element_tag() {
    const auto tag = cursor_.read_integer<std::uint64_t>("an element tag");
    if (tag == 0) cursor_.fail("element tag 0: Gmsh tags start at 1");
    return tag;
  }

  std::uint32_t read_node_reference() {
    const auto tag = cursor_.read_integer<std::uint64_t>("a node tag");
    const std::uint32_t index = tag_map_.find(tag);
    if (index == TagMap::none) cursor_.fail(fmt::format("node tag {} is not in $Nodes", tag));
    return index;
  }

  void skip_elements(int type, const ElementType* known, std::size_t count) {
    if (known) {
      for (std::size_t i = 0; i < count * (known->nodes + 1); ++i) cursor_.read_integer<std::uint64_t>("an element tag or node tag");
    } else {
      // An element type this reader does not know: Gmsh writes one element per line.
      cursor_.rest_of_line();
      for (std::size_t i = 0; i < count; ++i) {
        if (cursor_.remaining_bytes() == 0) cursor_.fail("unexpected end of file in $Elements");
        cursor_.rest_of_line();
      }
    }
    report_.skipped[fmt::format("gmsh element type {} ({})", type, known ? known->name : "unknown")] += count;
  }

  ReadResult finish() {
    name_labels();
    report_.format = "gmsh";
    report_.vertex_numbers_are_ids = true;
    report_.hex_numbers_are_ids = !hex_tags_repeat_;
    return detail::build_read_result(std::move(source_), std::move(report_), cursor_.source());
  }

  TextCursor cursor_;
  ReadReport report_;
  bool format_seen_ = false;
  bool nodes_seen_ = false;
  bool elements_seen_ = false;
  bool hex_tags_repeat_ = false;
  std::map<std::int64_t, int> volume_physical_;
  std::map<std::int64_t, int> surface_physical_;
  std::map<std::pair<int, int>, std::string> physical_names_;  // by (dimension, physical tag)
  // What is read goes here; findings name nodes and elements by their tags.
  HexMeshSource source_;
  TagMap tag_map_;
};

}  // namespace

ReadResult read_gmsh(std::string_view text, const std::string& source, const ReadOptions& options) {
  return GmshReader(text, source, options).read();
}

void write_gmsh(std::ostream& out, const HexMesh& mesh, const WriteOptions& options) {
  detail::write_gmsh_lists(out, detail::export_vertex_lists(mesh, "Gmsh .msh", options), options);
}

namespace detail {

namespace {

// The smallest and largest of the numbers of `count` entities ({0, 0} when there are none).
std::pair<std::uint64_t, std::uint64_t> tag_range(const FileNumbers& numbers, std::size_t count) {
  if (count == 0) return {0, 0};
  if (numbers.numbers.empty()) return {numbers.first, numbers.first + count - 1};
  const auto [low, high] = std::minmax_element(numbers.numbers.begin(), numbers.numbers.end());
  return {*low, *high};
}

}  // namespace

// Whether Gmsh reads `name` back as written between double quotes on one line (at most 127 characters).
bool gmsh_can_name(const std::string& name) {
  return !name.empty() && name.size() <= 127 &&
         std::none_of(name.begin(), name.end(),
                      [](char c) { return c == '"' || (static_cast<unsigned char>(c) < 0x20 && c != '\t'); });
}

// $PhysicalNames for the labels of `labelled` that `names` names (and Gmsh can hold), as groups of `dim`.
template <class ByLabel>
void add_physical_names(int dim, const ByLabel& labelled, const std::map<int, std::string>& names,
                        const WriteOptions& options, std::vector<std::string>& lines) {
  for (const auto& [label, members] : labelled) {
    const auto name = names.find(label);
    if (label == 0 || name == names.end()) continue;
    if (gmsh_can_name(name->second)) {
      lines.push_back(fmt::format("{} {} \"{}\"\n", dim, label, name->second));
    } else if (options.warning) {
      options.warning(fmt::format("physical {} {} is named '{}', which Gmsh cannot hold (at most 127 characters, "
                                  "no double quote, line end or other control character): written without its name",
                                  dim == 3 ? "volume" : "surface", label, name->second));
    }
  }
}

// One volume entity per hex label (label 0: no physical group) and one surface entity per face label, the
// label its physical tag, named as WriteOptions::label_names names it; all nodes on the first volume.
void write_gmsh_lists(std::ostream& out, const HexMeshSource& lists, const WriteOptions& options) {
  const WriteProgress progress(options, lists.points.size() + lists.hexes.size());
  std::map<int, std::vector<std::size_t>> hexes_by_label;
  for (std::size_t i = 0; i < lists.hexes.size(); ++i) hexes_by_label[lists.hex_labels[i]].push_back(i);
  std::map<int, std::vector<std::size_t>> faces_by_label;  // labels are never 0 here
  for (std::size_t i = 0; i < lists.faces.size(); ++i) faces_by_label[lists.face_labels[i]].push_back(i);
  // Once a file has a physical group, Gmsh saves only the elements in one, and meshio refuses a volume
  // without one beside those with.
  if (!faces_by_label.empty() || hexes_by_label.size() > 1)
    (void)move_unlabelled_hexes(hexes_by_label, options,
                                "Gmsh and meshio keep only the elements of a physical group once a file has one");
  if (hexes_by_label.empty()) hexes_by_label[0];

  Vec3 low = Vec3::Zero(), high = Vec3::Zero();
  if (!lists.points.empty()) {
    low = high = lists.points.front();
    for (const Vec3& p : lists.points) {
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
  }

  fmt::memory_buffer buffer;
  auto to = std::back_inserter(buffer);
  fmt::format_to(to, "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
  std::vector<std::string> physical_names;
  add_physical_names(2, faces_by_label, options.label_names.quads, options, physical_names);
  add_physical_names(3, hexes_by_label, options.label_names.hexes, options, physical_names);
  if (options.warning && std::any_of(options.label_names.vertices.begin(), options.label_names.vertices.end(), [&](const auto& named) {
        return std::find(lists.point_labels.begin(), lists.point_labels.end(), named.first) != lists.point_labels.end();
      }))
    options.warning("the names of vertex labels are not written: Gmsh keeps vertex labels as the $NodeData view "
                    "\"label\", which has no names");
  if (!physical_names.empty()) {
    fmt::format_to(to, "$PhysicalNames\n{}\n", physical_names.size());
    for (const std::string& line : physical_names) fmt::format_to(to, "{}", line);
    fmt::format_to(to, "$EndPhysicalNames\n");
  }
  fmt::format_to(to, "$Entities\n0 0 {} {}\n", faces_by_label.size(), hexes_by_label.size());
  int surface = 1;
  for (const auto& [label, faces] : faces_by_label)
    fmt::format_to(to, "{} {} {} {} {} {} {} 1 {} 0\n", surface++, low.x(), low.y(), low.z(), high.x(), high.y(),
                   high.z(), label);
  int volume = 1;
  for (const auto& [label, hexes] : hexes_by_label) {
    fmt::format_to(to, "{} {} {} {} {} {} {} ", volume++, low.x(), low.y(), low.z(), high.x(), high.y(), high.z());
    if (label == 0) fmt::format_to(to, "0 0\n");
    else fmt::format_to(to, "1 {} 0\n", label);
  }
  fmt::format_to(to, "$EndEntities\n");

  const std::size_t n = lists.points.size();
  const auto node = [&](std::size_t i) { return lists.point_numbers.number(i); };
  const auto [min_node, max_node] = tag_range(lists.point_numbers, n);
  fmt::format_to(to, "$Nodes\n{} {} {} {}\n", n ? 1 : 0, n, min_node, max_node);
  if (n > 0) fmt::format_to(to, "3 1 0 {}\n", n);
  for (std::size_t i = 0; i < n; ++i) {
    fmt::format_to(to, "{}\n", node(i));
    flush_buffer(out, buffer, flush_threshold);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = lists.points[i];
    fmt::format_to(to, "{} {} {}\n", p.x(), p.y(), p.z());
    flush_buffer(out, buffer, flush_threshold);
    progress.item(i);
  }
  fmt::format_to(to, "$EndNodes\n");

  const std::size_t m = lists.hexes.size() + lists.faces.size();
  std::size_t blocks = faces_by_label.size();
  for (const auto& [label, hexes] : hexes_by_label) blocks += !hexes.empty();
  // Hexes keep the numbers given (without: 1, 2, ... in the order written); the quads of labelled faces are
  // numbered after the largest.
  const auto given = tag_range(lists.hex_numbers, lists.hexes.size());
  const bool numbered = !lists.hex_numbers.noun.empty() &&
                        given.second <= std::numeric_limits<std::uint64_t>::max() - lists.faces.size();
  const auto [min_hex, max_hex] = numbered ? given : tag_range(FileNumbers{"", 1, {}}, lists.hexes.size());
  std::uint64_t tag = numbered ? max_hex + 1 : 1;
  fmt::format_to(to, "$Elements\n{} {} {} {}\n", blocks, m, min_hex, max_hex + lists.faces.size());
  volume = 1;
  for (const auto& [label, hexes] : hexes_by_label) {
    const int entity = volume++;
    if (hexes.empty()) continue;
    fmt::format_to(to, "3 {} {} {}\n", entity, gmsh_hexahedron, hexes.size());
    for (std::size_t i : hexes) {
      const auto& h = lists.hexes[i];
      fmt::format_to(to, "{} {} {} {} {} {} {} {} {}\n", numbered ? lists.hex_numbers.number(i) : tag++, node(h[0]), node(h[1]), node(h[2]),
                     node(h[3]), node(h[4]), node(h[5]), node(h[6]), node(h[7]));
      flush_buffer(out, buffer, flush_threshold);
      progress.item(n + i);
    }
  }
  surface = 1;
  for (const auto& [label, faces] : faces_by_label) {
    fmt::format_to(to, "2 {} {} {}\n", surface++, gmsh_quad, faces.size());
    for (std::size_t i : faces) {
      const auto& f = lists.faces[i];
      fmt::format_to(to, "{} {} {} {} {}\n", tag++, node(f[0]), node(f[1]),
                     node(f[2]), node(f[3]));
      flush_buffer(out, buffer, flush_threshold);
    }
  }
  fmt::format_to(to, "$EndElements\n");
  // Vertex labels as a node-data view named "label" (one string tag, time 0, step 0, 1 component).
  if (std::any_of(lists.point_labels.begin(), lists.point_labels.end(), [](int l) { return l != 0; })) {
    fmt::format_to(to, "$NodeData\n1\n\"label\"\n1\n0\n3\n0\n1\n{}\n", n);
    for (std::size_t i = 0; i < n; ++i) {
      fmt::format_to(to, "{} {}\n", node(i), lists.point_labels[i]);
      flush_buffer(out, buffer, flush_threshold);
    }
    fmt::format_to(to, "$EndNodeData\n");
  }
  flush_buffer(out, buffer);
  progress.finish();
}

}  // namespace detail

}  // namespace hexdual
