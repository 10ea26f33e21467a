// Operations by name, on entities named so that scripts survive renumbering.
//
// An entity is named by id ("quad:12"), by a point ("quad@0.5,0.5,1": the quad, hex, edge or vertex whose
// centroid is nearest), or, for vertices and hexes, by the number the input file gives it ("hex#1017":
// Abaqus element 1017; see resolve_file_number). A call is a name and its entities, as a script line holds it:
//   ap QUAD            atomic pillow                 ap-inverse HEX     remove the pillow HEX is in
//   fs QUAD            face shrink                   fs-inverse QUAD    undo a face shrink (QUAD = inner quad)
//   oc QUAD QUAD       open-collapse, two-quad form (k = 1, 2 or 3 shared edges; the second merges into the first)
//   oc-inverse QUAD QUAD   the open-collapse that undoes an OC1: the two-quad form with 3 shared edges (OC3)
//   oc-patch QUAD... / QUAD...   the patch form: the kept group, "/", the merged group
//   pillow HEX...      a new sheet around the hexes, along their faces toward other hexes (ops/pillow.h)
//   pillow-boundary HEX...   the same, along their faces on the mesh boundary too
//   extract-sheet EDGE    removes the sheet through EDGE, collapsing its edges (ops/extract_sheet.h)
//   dice-sheet EDGE K     splits the sheet through EDGE into K parallel sheets (ops/dice_sheet.h)
//   dice-sheet EDGE T1,T2,... from=VERTEX   the same with those relative thicknesses, the first at the
//                      end VERTEX of EDGE (from= may be left out when the list is symmetric)
//   dice-sheet ... curved[=DEG]   either, with the new boundary vertices on curves through the boundary
//                      (DiceOptions::curved_boundary; DEG the feature angle, 30 unless given)
//   refine K [curved[=DEG]]   every hex into K^3 hexes (ops/refine_uniformly.h), curved as for dice-sheet
// A pillow also takes sets of hexes, and pillows their union: "label=7" (every hex labelled 7, a material)
// and "box=X0,Y0,Z0,X1,Y1,Z1" (every hex whose centroid is in the box, bounds included).
// Where a point names several entities equally near (the two quads on one vertex set after an atomic
// pillow), the call takes the one on which the operation's preconditions hold. Legal places that make the
// same mesh are one place, and the lowest ids are taken: the two hexes of one pillow for ap-inverse, the
// same two quads in either order for oc and oc-inverse, two edges of one sheet for extract-sheet and dice-sheet. If that
// still leaves more than one, the call fails and lists them. The patch form and the pillow take no ties: each of their points must name one entity.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "hexdual/mesh/file_numbers.h"
#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/topology/topology_change.h"

namespace hexdual {

enum class EntityKind { vertex, edge, quad, hex };

struct EntitySelector {
  EntityKind kind = EntityKind::quad;
  std::optional<std::uint32_t> id;           ///< by id, or
  std::optional<std::uint64_t> file_number;  ///< by the input file's number (until resolved to an id), or
  Vec3 point = Vec3::Zero();                 ///< by nearest centroid, or
  std::optional<int> label;                  ///< a set (pillow only): every hex with this label, or
  std::optional<std::array<Vec3, 2>> box;    ///< a set (pillow only): every hex whose centroid is in the box
  std::string text;                          ///< as written
};

struct OperationCall {
  std::string name;
  std::vector<EntitySelector> arguments;  ///< for oc-patch: kept group, then merged group; dice-sheet: edge, from vertex
  std::size_t kept_count = 0;             ///< oc-patch: how many arguments are in the kept group
  std::optional<int> parts;               ///< dice-sheet: how many sheets of equal thickness (refine: pieces), or
  std::vector<double> thicknesses;        ///< dice-sheet: the new sheets' relative thicknesses
  std::string thickness_text;             ///< dice-sheet: the number or list as written
  bool curved = false;                    ///< dice-sheet, refine: "curved" (the options' curved_boundary)
  std::optional<double> feature_angle;    ///< dice-sheet, refine: DEG of "curved=DEG"
  std::size_t line = 0;                   ///< 1-based line in a script, 0 on a command line
  std::string text;                       ///< as written
};

/// A line of a script (or of a flip recipe) that cannot be parsed; what() is "line N: what is wrong".
class ScriptError : public std::invalid_argument {
 public:
  ScriptError(std::size_t line, const std::string& message)
      : std::invalid_argument("line " + std::to_string(line) + ": " + message), line_(line), message_(message) {}
  [[nodiscard]] std::size_t line() const { return line_; }
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  std::size_t line_;
  std::string message_;
};

/// Parses "quad:12", "quad@x,y,z", "hex#1017" or "vertex#9"; throws std::invalid_argument naming what is
/// wrong.
[[nodiscard]] EntitySelector parse_selector(std::string_view text);
/// Parses one call, e.g. "fs quad@0.5,0.5,1"; throws std::invalid_argument.
[[nodiscard]] OperationCall parse_operation(std::string_view text, std::size_t line = 0);
/// Parses a script: one call a line; blank lines and comments are ignored. A comment starts at a '#' at the
/// start of a line or after a blank, so that "hex#1017" in a call is a selector. Throws ScriptError for
/// the first bad line.
[[nodiscard]] std::vector<OperationCall> parse_script(std::string_view text);
/// The names parse_operation accepts.
[[nodiscard]] std::vector<std::string> operation_names();

/// A selector by file number ("hex#1017") turned into the id of the live vertex or hex that the numbers
/// (ReadReport::vertex_numbers, hex_numbers of the file read) give that number; other selectors as they
/// are. Throws OperationError("select", "entity-exists") when no live entity has the number.
[[nodiscard]] EntitySelector resolve_file_number(const HexMesh& mesh, const EntitySelector& selector,
                                                 const FileNumbers& vertex_numbers, const FileNumbers& hex_numbers);

/// The live entities a selector names: one for an id (throws OperationError when it is not alive),
/// every entity at the smallest centroid distance for a point, every hex of a set (throws when it names
/// none). A file number must be resolved first.
[[nodiscard]] std::vector<std::uint32_t> select_entities(const HexMesh& mesh, const EntitySelector& selector);

/// The call with every argument named by id ("fs quad:93"; its text written so), as the rules above pick
/// the entities: the place apply_operation would change. Throws OperationError as apply_operation does.
[[nodiscard]] OperationCall resolve_operation(const HexMesh& mesh, const OperationCall& call);

/// Resolves the call's entities and applies the operation, all-or-nothing. Throws OperationError (a
/// precondition failed, or the selection is ambiguous) with the mesh unchanged. When `resolved` is given,
/// it is set to the call as resolve_operation gives it (before anything changes): resolving once is half
/// the checking that resolve_operation then apply_operation would do.
TopologyChange apply_operation(HexMesh& mesh, const OperationCall& call, OperationCall* resolved = nullptr);

}  // namespace hexdual
