#include "hexdual/ops/operation_call.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "hexdual/ops/all_or_nothing.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/dice_sheet.h"
#include "hexdual/ops/extract_sheet.h"
#include "hexdual/ops/face_shrink.h"
#include "hexdual/ops/open_collapse.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/ops/pillow.h"
#include "hexdual/ops/refine_uniformly.h"
#include "hexdual/topology/sheet_edges.h"

namespace hexdual {

namespace {

struct KindName {
  EntityKind kind;
  std::string_view name;
};
constexpr KindName kind_names[] = {
    {EntityKind::vertex, "vertex"}, {EntityKind::edge, "edge"}, {EntityKind::quad, "quad"}, {EntityKind::hex, "hex"}};

std::string_view kind_name(EntityKind kind) {
  for (const KindName& k : kind_names)
    if (k.kind == kind) return k.name;
  return "?";
}

// `text` in quotes, cut to 200 characters: an error names what it is about without echoing a huge token.
// Control characters are shown as \xNN: a NUL would end the message where C strings are read.
std::string quoted(std::string_view text) {
  constexpr std::size_t shown = 200;  // a patch call of several quads, not a runaway token
  std::string result = "'";
  for (const char c : text.substr(0, shown)) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) result += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
    else result += c;
  }
  return result + (text.size() > shown ? "...'" : "'");
}

// `text` without the '+' people write before a number ("+3"), which std::from_chars does not take.
std::string_view without_plus(std::string_view text) {
  if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  return text;
}

double parse_number(std::string_view text, std::string_view whole) {
  const std::string_view number = without_plus(text);
  double value = 0.0;
  const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), value);
  const bool whole_text = !number.empty() && end == number.data() + number.size();
  if (whole_text && error == std::errc::result_out_of_range) {
    // Too large, or so small that it is 0 (or a denormal) as a double: strtod tells which.
    value = std::strtod(std::string(number).c_str(), nullptr);
    if (!std::isfinite(value)) throw std::invalid_argument(quoted(whole) + ": " + quoted(text) + " is too large");
    return value;
  }
  if (!whole_text || error != std::errc() || !std::isfinite(value))
    throw std::invalid_argument(quoted(whole) + ": " + quoted(text) + " is not a number");
  return value;
}

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

std::vector<std::string_view> words(std::string_view text) {
  std::vector<std::string_view> result;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    const std::size_t start = i;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i > start) result.push_back(text.substr(start, i - start));
  }
  return result;
}

// The operations by name: how many entities of which kind, and how to check and apply them.
struct OperationSpec {
  std::string_view name;
  std::vector<EntityKind> kinds;  // none for refine (the patch form and the pillow are parsed apart)
  std::function<void(const HexMesh&, const std::vector<std::uint32_t>&, const OperationCall&)> check;
  std::function<TopologyChange(HexMesh&, const std::vector<std::uint32_t>&, const OperationCall&)> apply;
};

void require_three_shared_edges(const HexMesh& mesh, QuadHandle a, QuadHandle b) {
  const OpenCollapsePatch patch = open_collapse_two_quad_patch(mesh, a, b);
  if (patch.path.size() != 3)
    throw OperationError("open-collapse-inverse", "three-shared-edges",
                         "quads " + std::to_string(a.index()) + " and " + std::to_string(b.index()) + " share " +
                             std::to_string(patch.path.size()) + (patch.path.size() == 1 ? " edge" : " edges") +
                             "; the inverse of an OC1 is the OC of two quads that share 3 edges");
}

DiceOptions dice_options(const OperationCall& call) {
  DiceOptions options;
  options.curved_boundary = call.curved;
  if (call.feature_angle) options.feature_angle_degrees = *call.feature_angle;
  return options;
}

RefineOptions refine_options(const OperationCall& call) {
  RefineOptions options;
  options.curved_boundary = call.curved;
  if (call.feature_angle) options.feature_angle_degrees = *call.feature_angle;
  return options;
}

// A dice-sheet call's thicknesses (none for a number of sheets) in the direction of its edge: reversed when
// its from= vertex is the edge's second vertex; refused when that vertex is not an end of the edge.
std::vector<double> dice_thicknesses(const HexMesh& mesh, const std::vector<std::uint32_t>& ids, const OperationCall& call) {
  std::vector<double> thicknesses = call.thicknesses;
  if (ids.size() < 2) return thicknesses;
  const EdgeHandle edge(ids[0]);
  const VertexHandle from(ids[1]);
  if (!mesh.topology().is_alive(edge)) return thicknesses;  // dice_sheet names it
  const auto ends = mesh.topology().edge_vertices(edge);
  if (from != ends[0] && from != ends[1])
    throw OperationError("dice-sheet", "from-an-end",
                         "vertex " + std::to_string(from.index()) + " is not an end of edge " +
                             std::to_string(edge.index()) + " (from= names the side the thicknesses start at)");
  if (from == ends[1]) std::reverse(thicknesses.begin(), thicknesses.end());
  return thicknesses;
}

const std::vector<OperationSpec>& operation_specs() {
  static const std::vector<OperationSpec> specs{
      {"ap", {EntityKind::quad},
       [](const HexMesh& m, const auto& a, const auto&) { check_atomic_pillow(m, QuadHandle(a[0])); },
       [](HexMesh& m, const auto& a, const auto&) { return atomic_pillow(m, QuadHandle(a[0])); }},
      {"ap-inverse", {EntityKind::hex},
       [](const HexMesh& m, const auto& a, const auto&) { check_atomic_pillow_inverse(m, HexHandle(a[0])); },
       [](HexMesh& m, const auto& a, const auto&) { return atomic_pillow_inverse(m, HexHandle(a[0])); }},
      {"fs", {EntityKind::quad},
       [](const HexMesh& m, const auto& a, const auto&) { check_face_shrink(m, QuadHandle(a[0])); },
       [](HexMesh& m, const auto& a, const auto&) { return face_shrink(m, QuadHandle(a[0])); }},
      {"fs-inverse", {EntityKind::quad},
       [](const HexMesh& m, const auto& a, const auto&) { check_face_shrink_inverse(m, QuadHandle(a[0])); },
       [](HexMesh& m, const auto& a, const auto&) { return face_shrink_inverse(m, QuadHandle(a[0])); }},
      {"oc", {EntityKind::quad, EntityKind::quad},
       [](const HexMesh& m, const auto& a, const auto&) { check_open_collapse(m, QuadHandle(a[0]), QuadHandle(a[1])); },
       [](HexMesh& m, const auto& a, const auto&) { return open_collapse(m, QuadHandle(a[0]), QuadHandle(a[1])); }},
      {"oc-inverse", {EntityKind::quad, EntityKind::quad},
       [](const HexMesh& m, const auto& a, const auto&) {
         require_three_shared_edges(m, QuadHandle(a[0]), QuadHandle(a[1]));
         check_open_collapse(m, QuadHandle(a[0]), QuadHandle(a[1]));
       },
       [](HexMesh& m, const auto& a, const auto&) { return open_collapse(m, QuadHandle(a[0]), QuadHandle(a[1])); }},
      {"extract-sheet", {EntityKind::edge},
       [](const HexMesh& m, const auto& a, const auto&) { check_extract_sheet(m, EdgeHandle(a[0])); },
       [](HexMesh& m, const auto& a, const auto&) { return extract_sheet(m, EdgeHandle(a[0])); }},
      {"dice-sheet", {EntityKind::edge},
       [](const HexMesh& m, const auto& a, const OperationCall& c) {
         const std::vector<double> thicknesses = dice_thicknesses(m, a, c);
         if (c.parts) check_dice_sheet(m, EdgeHandle(a[0]), *c.parts, dice_options(c));
         else check_dice_sheet(m, EdgeHandle(a[0]), thicknesses, dice_options(c));
       },
       [](HexMesh& m, const auto& a, const OperationCall& c) {
         const std::vector<double> thicknesses = dice_thicknesses(m, a, c);
         return c.parts ? dice_sheet(m, EdgeHandle(a[0]), *c.parts, dice_options(c))
                        : dice_sheet(m, EdgeHandle(a[0]), thicknesses, dice_options(c));
       }},
      // A call made in code without a number is refused as 0 pieces (parts-in-range).
      {"refine", {},
       [](const HexMesh& m, const auto&, const OperationCall& c) { check_refine_uniformly(m, c.parts.value_or(0), refine_options(c)); },
       [](HexMesh& m, const auto&, const OperationCall& c) { return refine_uniformly(m, c.parts.value_or(0), {}, refine_options(c)); }},
  };
  return specs;
}

const OperationSpec* find_spec(std::string_view name) {
  for (const OperationSpec& spec : operation_specs())
    if (spec.name == name) return &spec;
  return nullptr;
}

std::string describe(const std::vector<std::uint32_t>& ids, const OperationCall& call) {
  std::string text;
  for (std::size_t i = 0; i < ids.size(); ++i)
    text += (i ? " " : "") + std::string(kind_name(call.arguments[i].kind)) + ":" + std::to_string(ids[i]);
  return text;
}

// Every combination of the candidates, in order; stops early when `visit` returns false.
void for_each_combination(const std::vector<std::vector<std::uint32_t>>& candidates,
                          const std::function<bool(const std::vector<std::uint32_t>&)>& visit) {
  std::vector<std::size_t> at(candidates.size(), 0);
  std::vector<std::uint32_t> ids(candidates.size());
  while (true) {
    for (std::size_t i = 0; i < candidates.size(); ++i) ids[i] = candidates[i][at[i]];
    if (!visit(ids)) return;
    std::size_t i = 0;
    while (i < candidates.size() && ++at[i] == candidates[i].size()) at[i++] = 0;
    if (i == candidates.size()) return;
  }
}

// Whether edge b is in a's sheet.
bool same_sheet(const HexTopology& t, EdgeHandle a, EdgeHandle b) {
  const std::vector<EdgeHandle> sheet = sheet_edges(t, a);
  return std::find(sheet.begin(), sheet.end(), b) != sheet.end();
}

// Whether the legal places all make the same mesh, so that a point naming several of them is no ambiguity:
// the two hexes of one pillow (ap-inverse removes the pillow either way), the same two quads in the
// other order (an OC merges them either way; only which quad's handle survives differs), or two edges of
// one sheet (extract-sheet removes it either way).
bool one_place(const HexMesh& mesh, const OperationCall& call, const std::vector<std::vector<std::uint32_t>>& legal) {
  const std::string_view operation = call.name;
  const HexTopology& t = mesh.topology();
  const std::vector<std::uint32_t>& first = legal.front();
  return std::all_of(legal.begin() + 1, legal.end(), [&](const std::vector<std::uint32_t>& ids) {
    if (operation == "ap-inverse") {
      const auto a = t.hex_quads(HexHandle(first[0]));
      const auto b = t.hex_quads(HexHandle(ids[0]));
      const auto shared = std::count_if(a.begin(), a.end(), [&](QuadHandle q) { return std::find(b.begin(), b.end(), q) != b.end(); });
      return shared == 5;  // the two hexes of a pillow share 5 quads
    }
    if (operation == "oc" || operation == "oc-inverse") return ids[0] == first[1] && ids[1] == first[0];
    if (operation == "extract-sheet") return same_sheet(t, EdgeHandle(first[0]), EdgeHandle(ids[0]));
    // Graded thicknesses start at the from= vertex: another vertex may start them on the other side.
    if (operation == "dice-sheet")
      return same_sheet(t, EdgeHandle(first[0]), EdgeHandle(ids[0])) &&
             (ids.size() < 2 || ids[1] == first[1] || call.parts || dice_thicknesses_symmetric(call.thicknesses));
    return false;
  });
}

bool is_pillow(std::string_view name) { return name == "pillow" || name == "pillow-boundary"; }

// Each of the selectors names one entity (the patch form and the pillow take no ties).
std::vector<std::uint32_t> one_each(const HexMesh& mesh, const OperationCall& call, const char* operation,
                                    const char* kinds) {
  std::vector<std::uint32_t> chosen;
  for (const EntitySelector& argument : call.arguments) {
    const std::vector<std::uint32_t> ids = select_entities(mesh, argument);
    if (ids.size() != 1)
      throw OperationError(operation, "unambiguous-selection",
                           quoted(argument.text) + " names " + std::to_string(ids.size()) + " " + kinds);
    chosen.push_back(ids[0]);
  }
  return chosen;
}

// A pillow's hexes: each selector's one hex, or all of a set's; each hex once.
std::vector<std::uint32_t> pillow_hexes(const HexMesh& mesh, const OperationCall& call) {
  std::vector<std::uint32_t> hexes;
  std::set<std::uint32_t> seen;
  for (const EntitySelector& argument : call.arguments) {
    const std::vector<std::uint32_t> ids = select_entities(mesh, argument);
    if (ids.size() != 1 && !argument.label && !argument.box)
      throw OperationError("pillow", "unambiguous-selection",
                           quoted(argument.text) + " names " + std::to_string(ids.size()) + " hexes");
    for (std::uint32_t id : ids)
      if (seen.insert(id).second) hexes.push_back(id);
  }
  return hexes;
}

TopologyChange apply_pillow(HexMesh& mesh, const OperationCall& call) {
  std::vector<HexHandle> hexes;
  for (const EntitySelector& argument : call.arguments) hexes.emplace_back(*argument.id);
  return pillow(mesh, hexes, call.name == "pillow" ? PillowSurface::toward_other_hexes : PillowSurface::with_boundary);
}

TopologyChange apply_patch(HexMesh& mesh, const OperationCall& call) {
  OpenCollapsePatch patch;
  const std::vector<std::uint32_t> ids = one_each(mesh, call, "open-collapse", "quads");
  for (std::size_t i = 0; i < ids.size(); ++i) (i < call.kept_count ? patch.kept : patch.merged).emplace_back(ids[i]);
  return open_collapse_patch(mesh, patch);
}

// `digits` as a number of type T, all of it; else std::invalid_argument naming `text`.
template <class T>
T whole_number(std::string_view digits, std::string_view text, const char* what) {
  const std::string_view number = without_plus(digits);
  T value = 0;
  const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), value);
  const bool whole = !number.empty() && end == number.data() + number.size();
  if (whole && error == std::errc::result_out_of_range)
    throw std::invalid_argument(quoted(text) + ": " + quoted(digits) + " is too large (or too small) for " + what);
  if (!whole || error != std::errc())
    throw std::invalid_argument(quoted(text) + ": " + quoted(digits) + " is not " + what);
  return value;
}

}  // namespace

namespace {

// A pillow's argument: "label=N", "box=X0,Y0,Z0,X1,Y1,Z1", or one hex as parse_selector reads it.
EntitySelector parse_hex_set(std::string_view text) {
  if (!text.starts_with("label=") && !text.starts_with("box=")) return parse_selector(text);
  EntitySelector selector;
  selector.kind = EntityKind::hex;
  selector.text = std::string(text);
  const std::string_view value = text.substr(text.find('=') + 1);
  if (text.starts_with("label=")) {
    selector.label = whole_number<int>(value, text, "a label");
    return selector;
  }
  const std::vector<std::string_view> parts = split(value, ',');
  if (parts.size() != 6) throw std::invalid_argument(quoted(text) + ": a box needs six numbers X0,Y0,Z0,X1,Y1,Z1");
  std::array<Vec3, 2> box;
  for (int i = 0; i < 6; ++i) box[i / 3][i % 3] = parse_number(parts[i], text);
  if ((box[0].array() > box[1].array()).any())
    throw std::invalid_argument(quoted(text) + ": the box's first corner must be its lowest (X0 <= X1 and so on)");
  selector.box = box;
  return selector;
}

}  // namespace

EntitySelector parse_selector(std::string_view text) {
  EntitySelector selector;
  selector.text = std::string(text);
  const std::size_t mark = text.find_first_of(":@#");
  if (mark == std::string_view::npos)
    throw std::invalid_argument(quoted(text) + ": name an entity as KIND:ID, KIND@X,Y,Z or KIND#NUMBER");
  const std::string_view kind = text.substr(0, mark);
  bool known = false;
  for (const KindName& k : kind_names)
    if (k.name == kind) {
      selector.kind = k.kind;
      known = true;
    }
  if (!known)
    throw std::invalid_argument(quoted(text) + ": the kind must be vertex, edge, quad or hex");
  const std::string_view rest = text.substr(mark + 1);
  if (text[mark] == '#') {
    if (selector.kind != EntityKind::vertex && selector.kind != EntityKind::hex)
      throw std::invalid_argument(quoted(text) + ": files number vertices and hexes only (vertex#N, hex#N)");
    selector.file_number = whole_number<std::uint64_t>(rest, text, "a number");
    return selector;
  }
  if (text[mark] == ':') {
    selector.id = whole_number<std::uint32_t>(rest, text, "an id");
    return selector;
  }
  const std::vector<std::string_view> parts = split(rest, ',');
  if (parts.size() != 3)
    throw std::invalid_argument(quoted(text) + ": a point needs three coordinates X,Y,Z");
  for (int i = 0; i < 3; ++i) selector.point[i] = parse_number(parts[i], text);
  return selector;
}

std::vector<std::string> operation_names() {
  std::vector<std::string> names;
  for (const OperationSpec& spec : operation_specs()) names.emplace_back(spec.name);
  names.emplace_back("oc-patch");
  names.emplace_back("pillow");
  names.emplace_back("pillow-boundary");
  return names;
}

namespace {

bool is_curved_token(std::string_view token) { return token == "curved" || token.starts_with("curved="); }

// "curved" or "curved=DEG" into the call.
void parse_curved(std::string_view token, OperationCall& call) {
  call.curved = true;
  if (token != "curved") call.feature_angle = parse_number(token.substr(7), token);
}

// "refine K [curved[=DEG]]": the number of pieces of each edge, and whether the new boundary vertices go on
// curves.
OperationCall parse_refine(const std::vector<std::string_view>& tokens, OperationCall call) {
  const std::string usage = "refine takes the number of pieces of each edge, e.g. \"refine 2\" or \"refine 3 curved=45\"";
  if (tokens.size() < 2) throw std::invalid_argument(usage);
  call.parts = whole_number<int>(tokens[1], tokens[1], "a number of pieces");
  if (tokens.size() == 4 && is_curved_token(tokens[2]) && is_curved_token(tokens[3]))
    throw std::invalid_argument("refine: curved is given twice");
  if (tokens.size() > 3) throw std::invalid_argument(usage);
  if (tokens.size() == 3) {
    if (!is_curved_token(tokens[2]))
      throw std::invalid_argument("refine: " + quoted(tokens[2]) + " should be curved or curved=DEG");
    parse_curved(tokens[2], call);
  }
  return call;
}

// "dice-sheet EDGE K" or "dice-sheet EDGE T1,T2,... [from=VERTEX] [curved[=DEG]]": the edge, then the
// thicknesses, then the vertex at the end of EDGE that they start from (needed unless they are symmetric)
// and whether the new boundary vertices go on curves, in either order.
OperationCall parse_dice(std::vector<std::string_view> tokens, OperationCall call) {
  const std::string usage = "dice-sheet takes an edge and a number of sheets or their thicknesses, e.g. "
                            "\"dice-sheet edge:12 3\", \"dice-sheet edge:12 1,2,4 from=vertex:5\" or "
                            "\"dice-sheet edge:12 3 curved=45\"";
  if (tokens.size() < 3 || tokens.size() > 5) throw std::invalid_argument(usage);
  // "curved[=DEG]" may come before or after from=: taken out first.
  if (const auto curved = std::find_if(tokens.begin() + 3, tokens.end(), is_curved_token); curved != tokens.end()) {
    if (std::find_if(curved + 1, tokens.end(), is_curved_token) != tokens.end())
      throw std::invalid_argument("dice-sheet: curved is given twice");
    parse_curved(*curved, call);
    tokens.erase(curved);
  }
  if (tokens.size() > 4) throw std::invalid_argument(usage);
  call.arguments.push_back(parse_selector(tokens[1]));
  if (call.arguments.back().kind != EntityKind::edge)
    throw std::invalid_argument("dice-sheet: " + quoted(tokens[1]) + " must be an edge");
  call.thickness_text = std::string(tokens[2]);
  if (tokens[2].find(',') == std::string_view::npos) {
    call.parts = whole_number<int>(tokens[2], tokens[2], "a number of sheets");
  } else {
    for (std::string_view part : split(tokens[2], ',')) call.thicknesses.push_back(parse_number(part, tokens[2]));
  }
  if (tokens.size() == 4) {
    if (!tokens[3].starts_with("from="))
      throw std::invalid_argument("dice-sheet: " + quoted(tokens[3]) + " should be from=VERTEX or curved[=DEG]");
    call.arguments.push_back(parse_selector(tokens[3].substr(5)));
    if (call.arguments.back().kind != EntityKind::vertex)
      throw std::invalid_argument("dice-sheet: " + quoted(tokens[3]) + " must name a vertex");
  } else if (std::ranges::all_of(call.thicknesses, [](double t) { return std::isfinite(t) && t > 0.0; }) &&
             !dice_thicknesses_symmetric(call.thicknesses)) {  // a bad thickness: the operation names it
    throw std::invalid_argument("dice-sheet: " + quoted(tokens[2]) +
                                " is not symmetric: add from=VERTEX, the end of the edge the first thickness is at");
  }
  return call;
}

}  // namespace

OperationCall parse_operation(std::string_view text, std::size_t line) {
  OperationCall call;
  call.line = line;
  std::vector<std::string_view> tokens = words(text);
  if (tokens.empty()) throw std::invalid_argument("an empty operation");
  for (std::string_view token : tokens) call.text += (call.text.empty() ? "" : " ") + std::string(token);
  call.name = std::string(tokens[0]);
  if (is_pillow(call.name)) {
    for (std::size_t i = 1; i < tokens.size(); ++i) {
      call.arguments.push_back(parse_hex_set(tokens[i]));
      if (call.arguments.back().kind != EntityKind::hex)
        throw std::invalid_argument(call.name + ": " + quoted(tokens[i]) + " is not a hex");
    }
    if (call.arguments.empty()) throw std::invalid_argument(call.name + ": give the hexes of the set");
    return call;
  }
  if (call.name == "oc-patch") {
    bool after_slash = false;
    for (std::size_t i = 1; i < tokens.size(); ++i) {
      if (tokens[i] == "/") {
        if (after_slash) throw std::invalid_argument("oc-patch: one '/' between the kept and the merged quads");
        after_slash = true;
        call.kept_count = call.arguments.size();
        continue;
      }
      call.arguments.push_back(parse_selector(tokens[i]));
      if (call.arguments.back().kind != EntityKind::quad)
        throw std::invalid_argument("oc-patch: " + quoted(tokens[i]) + " is not a quad");
    }
    if (!after_slash || call.kept_count == 0 || call.kept_count == call.arguments.size())
      throw std::invalid_argument("oc-patch: give the kept quads, '/', then the merged quads");
    return call;
  }
  const OperationSpec* spec = find_spec(call.name);
  if (spec == nullptr) {
    std::string known;
    for (const std::string& n : operation_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown operation " + quoted(call.name) + " (known: " + known + ")");
  }
  if (call.name == "dice-sheet") return parse_dice(tokens, call);
  if (call.name == "refine") return parse_refine(tokens, call);
  if (tokens.size() - 1 != spec->kinds.size())
    throw std::invalid_argument(call.name + " takes " + std::to_string(spec->kinds.size()) +
                                (spec->kinds.size() == 1 ? " entity, not " : " entities, not ") +
                                std::to_string(tokens.size() - 1));
  for (std::size_t i = 1; i < tokens.size(); ++i) {
    call.arguments.push_back(parse_selector(tokens[i]));
    if (call.arguments.back().kind != spec->kinds[i - 1])
      throw std::invalid_argument(call.name + ": " + quoted(tokens[i]) + " must be " +
                                  (spec->kinds[i - 1] == EntityKind::edge ? "an " : "a ") +
                                  std::string(kind_name(spec->kinds[i - 1])));
  }
  return call;
}

namespace {

// Where a line's comment starts: a '#' at the start or after a blank (inside a word it names a file number,
// "hex#1017"); the line's length when there is none.
std::size_t comment_start(std::string_view row) {
  for (std::size_t i = 0; i < row.size(); ++i)
    if (row[i] == '#' && (i == 0 || std::isspace(static_cast<unsigned char>(row[i - 1])))) return i;
  return row.size();
}

}  // namespace

std::vector<OperationCall> parse_script(std::string_view text) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // a UTF-8 byte order mark, as some editors write
  std::vector<OperationCall> calls;
  std::size_t line = 0;
  for (std::string_view row : split(text, '\n')) {
    ++line;
    row = row.substr(0, comment_start(row));
    if (words(row).empty()) continue;
    try {
      calls.push_back(parse_operation(row, line));
    } catch (const std::invalid_argument& error) {
      throw ScriptError(line, error.what());
    }
  }
  return calls;
}

EntitySelector resolve_file_number(const HexMesh& mesh, const EntitySelector& selector,
                                   const FileNumbers& vertex_numbers, const FileNumbers& hex_numbers) {
  if (!selector.file_number) return selector;
  const HexTopology& t = mesh.topology();
  const bool vertex = selector.kind == EntityKind::vertex;
  const FileNumbers& numbers = vertex ? vertex_numbers : hex_numbers;
  const std::uint32_t capacity = vertex ? t.vertex_capacity() : t.hex_capacity();
  std::vector<std::uint32_t> found;
  for (std::uint32_t i = 0; i < capacity; ++i) {
    const bool alive = vertex ? t.is_alive(VertexHandle(i)) : t.is_alive(HexHandle(i));
    if (alive && numbers.covers(i) && numbers.number(i) == *selector.file_number) found.push_back(i);
  }
  const std::string noun = numbers.noun.empty() ? std::string(kind_name(selector.kind)) : numbers.noun;
  const std::string named = noun + " " + std::to_string(*selector.file_number);
  if (found.empty())
    throw OperationError("select", "entity-exists", quoted(selector.text) + ": the mesh has no " + named + " of the input file");
  if (found.size() > 1) {
    std::string ids;
    for (std::size_t k = 0; k < found.size() && k < 8; ++k) ids += (k ? ", " : "") + std::to_string(found[k]);
    throw OperationError("select", "unambiguous-selection",
                         quoted(selector.text) + ": the input file numbers " + std::to_string(found.size()) + " " +
                             (vertex ? "vertices " : "hexes ") + named + " (ids " + ids + ")");
  }
  EntitySelector resolved = selector;
  resolved.file_number.reset();
  resolved.id = found.front();
  return resolved;
}

std::vector<std::uint32_t> select_entities(const HexMesh& mesh, const EntitySelector& selector) {
  const HexTopology& t = mesh.topology();
  auto alive = [&](std::uint32_t i) {
    switch (selector.kind) {
      case EntityKind::vertex: return t.is_alive(VertexHandle(i));
      case EntityKind::edge: return t.is_alive(EdgeHandle(i));
      case EntityKind::quad: return t.is_alive(QuadHandle(i));
      case EntityKind::hex: return t.is_alive(HexHandle(i));
    }
    return false;
  };
  if (selector.id) {
    if (!alive(*selector.id))
      throw OperationError("select", "entity-exists", quoted(selector.text) + " does not exist");
    return {*selector.id};
  }
  if (selector.label || selector.box) {
    std::vector<std::uint32_t> members;
    for (HexHandle h : t.hexes()) {
      const Vec3 c = mesh.centroid(h);
      const bool in = selector.label ? mesh.hex_label(h) == *selector.label
                                     : ((c.array() >= (*selector.box)[0].array()) && (c.array() <= (*selector.box)[1].array())).all();
      if (in) members.push_back(h.index());
    }
    if (members.empty()) throw OperationError("select", "entity-exists", quoted(selector.text) + " names no hex");
    return members;
  }
  if (selector.file_number)
    throw OperationError("select", "entity-exists",
                         quoted(selector.text) + " names an entity by the input file's number, which is not known here");
  auto centroid = [&](std::uint32_t i) -> Vec3 {
    switch (selector.kind) {
      case EntityKind::vertex: return mesh.position(VertexHandle(i));
      case EntityKind::edge: return mesh.centroid(EdgeHandle(i));
      case EntityKind::quad: return mesh.centroid(QuadHandle(i));
      case EntityKind::hex: return mesh.centroid(HexHandle(i));
    }
    return Vec3::Zero();
  };
  const std::uint32_t capacity = selector.kind == EntityKind::vertex ? t.vertex_capacity()
                                 : selector.kind == EntityKind::edge ? t.edge_capacity()
                                 : selector.kind == EntityKind::quad ? t.quad_capacity()
                                                                      : t.hex_capacity();
  std::vector<std::pair<double, std::uint32_t>> distances;
  double best = std::numeric_limits<double>::infinity();
  for (std::uint32_t i = 0; i < capacity; ++i) {
    if (!alive(i)) continue;
    const double d = (centroid(i) - selector.point).norm();
    best = std::min(best, d);
    distances.emplace_back(d, i);
  }
  if (distances.empty())
    throw OperationError("select", "entity-exists", quoted(selector.text) + ": the mesh has no such entities");
  // Equally near: within a relative 1e-9 of the nearest (the two quads of a pillow have equal centroids).
  const double tolerance = 1e-9 * std::max(1.0, best + selector.point.norm());
  std::vector<std::uint32_t> nearest;
  for (const auto& [d, i] : distances)
    if (d <= best + tolerance) nearest.push_back(i);
  return nearest;
}

namespace {

// A dice-sheet call's number of sheets or thicknesses as written, or as a call made in code holds them.
std::string dice_sizes_text(const OperationCall& call) {
  if (!call.thickness_text.empty()) return call.thickness_text;
  if (call.parts) return std::to_string(*call.parts);
  std::string text;
  for (double thickness : call.thicknesses) text += (text.empty() ? "" : ",") + fmt::format("{}", thickness);
  return text;
}

// The call with each argument as the id it resolved to, and its text as it would be written so.
// (A pillow's sets become their hexes, so there may be more ids than arguments.)
OperationCall by_ids(const OperationCall& call, const std::vector<std::uint32_t>& ids) {
  OperationCall resolved = call;
  resolved.arguments.clear();
  std::string text = call.name;
  if (call.name == "refine" && call.parts) text += " " + std::to_string(*call.parts);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    EntitySelector& argument = resolved.arguments.emplace_back();
    argument.kind = i < call.arguments.size() ? call.arguments[i].kind : EntityKind::hex;
    argument.id = ids[i];
    argument.text = std::string(kind_name(argument.kind)) + ":" + std::to_string(ids[i]);
    if (call.name == "oc-patch" && i == call.kept_count) text += " /";
    if (call.name == "dice-sheet" && i == 1) text += " from=";
    else text += " ";
    text += argument.text;
    if (call.name == "dice-sheet" && i == 0) text += " " + dice_sizes_text(call);
  }
  if (call.curved) text += call.feature_angle ? fmt::format(" curved={}", *call.feature_angle) : std::string(" curved");
  resolved.text = std::move(text);
  return resolved;
}

OperationCall resolve_patch(const HexMesh& mesh, const OperationCall& call) {
  return by_ids(call, one_each(mesh, call, "open-collapse", "quads"));
}

}  // namespace

OperationCall resolve_operation(const HexMesh& mesh, const OperationCall& call) {
  if (call.name == "oc-patch") return resolve_patch(mesh, call);
  if (is_pillow(call.name)) {
    const OperationCall resolved = by_ids(call, pillow_hexes(mesh, call));
    std::vector<HexHandle> hexes;
    for (const EntitySelector& argument : resolved.arguments) hexes.emplace_back(*argument.id);
    check_pillow(mesh, hexes, call.name == "pillow" ? PillowSurface::toward_other_hexes : PillowSurface::with_boundary);
    return resolved;
  }
  const OperationSpec* spec = find_spec(call.name);
  if (spec == nullptr) throw OperationError(call.name, "known-operation", "unknown operation " + quoted(call.name));
  std::vector<std::vector<std::uint32_t>> candidates;
  for (const EntitySelector& selector : call.arguments) candidates.push_back(select_entities(mesh, selector));
  std::vector<std::vector<std::uint32_t>> legal;
  std::optional<OperationError> first_failure;
  std::size_t tried = 0;
  for_each_combination(candidates, [&](const std::vector<std::uint32_t>& ids) {
    if (++tried > 64) return false;  // a point that names many entities: report what was tried
    try {
      spec->check(mesh, ids, call);
      legal.push_back(ids);
    } catch (const OperationError& error) {
      if (!first_failure) first_failure = error;
    }
    return true;
  });
  if (legal.empty()) {
    // Two selectors written differently that pick one quad: say so ("is given twice" reads as a typo).
    if (first_failure->precondition() == "same-quad" && candidates.size() == 2 && candidates[0].size() == 1 &&
        candidates[0] == candidates[1] && call.arguments[0].text != call.arguments[1].text)
      throw OperationError(first_failure->operation(), "same-quad",
                           quoted(call.arguments[0].text) + " and " + quoted(call.arguments[1].text) +
                               " both select quad " + std::to_string(candidates[0][0]) + ": give two different quads");
    throw *first_failure;
  }
  if (legal.size() > 1 && one_place(mesh, call, legal)) legal = {*std::min_element(legal.begin(), legal.end())};
  if (legal.size() > 1) {
    std::string options;
    constexpr std::size_t listed = 8;
    for (std::size_t i = 0; i < std::min(listed, legal.size()); ++i) options += (i ? "; " : "") + describe(legal[i], call);
    if (legal.size() > listed) options += "; and " + std::to_string(legal.size() - listed) + " more";
    throw OperationError(call.name, "unambiguous-selection",
                         quoted(call.text) + " names more than one legal place: " + options);
  }
  return by_ids(call, legal.front());
}

TopologyChange apply_operation(HexMesh& mesh, const OperationCall& call, OperationCall* resolved_call) {
  const OperationCall resolved = resolve_operation(mesh, call);
  if (resolved_call != nullptr) *resolved_call = resolved;
  if (call.name == "oc-patch") return apply_patch(mesh, resolved);
  if (is_pillow(call.name)) return apply_pillow(mesh, resolved);
  std::vector<std::uint32_t> ids;
  for (const EntitySelector& argument : resolved.arguments) ids.push_back(*argument.id);
  const OperationSpec* spec = find_spec(call.name);
  return all_or_nothing(mesh, [&] { return spec->apply(mesh, ids, resolved); });
}

}  // namespace hexdual
