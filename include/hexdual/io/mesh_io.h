// Reading and writing hex meshes: the shared vocabulary of every format, and dispatch by file extension.
//
// Formats: MEDIT .mesh (ASCII), legacy VTK .vtk (ASCII and BINARY), VTU .vtu (write), Gmsh .msh 4.1
// (ASCII), Abaqus .inp, OpenVolumeMesh .ovm (ASCII) and Exodus II .exo .e .ex2 .g (netCDF, through
// libnetcdf). .ovm stores faces and cells explicitly and so holds every state of the topology kernel; the
// others store hexes as vertex lists and are rebuilt by build_hex_mesh, so a writer refuses a state they
// cannot hold (see representable_as_vertex_lists) rather than write it wrong.
//
// Readers take the whole file in memory, never trust a count the data does not back, and throw ParseError
// naming the source and line (0 in binary data). They report what they skipped (other cell types, other
// sections).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "hexdual/mesh/file_numbers.h"
#include "hexdual/mesh/finding.h"
#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/mesh/progress_callback.h"

namespace hexdual {

/// A file that cannot be read as what it claims to be. what() is "SOURCE:LINE: message" (":LINE" is left
/// out when the line is unknown, e.g. in binary data).
class ParseError : public std::runtime_error {
 public:
  ParseError(std::string source, std::size_t line, const std::string& message);
  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] std::size_t line() const { return line_; }  ///< 1-based, 0 when unknown
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  std::string source_;
  std::size_t line_;
  std::string message_;
};

/// A mesh state that the chosen format cannot hold; what() names the entities and suggests .ovm.
class UnrepresentableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReadOptions {
  ProgressCallback progress;
  /// For formats that name other files (Abaqus *INCLUDE and INPUT=): the text of the file `name` names.
  /// read_mesh reads it beside the file read (or as given, when absolute); unset, such a line is an error.
  /// Throws (e.g. std::runtime_error) when the file cannot be read.
  std::function<std::string(const std::string& name)> open_included;
};

/// The names a file gives the labels of each kind of entity, e.g. hexes {1: "STEEL"} (an Abaqus element set,
/// an Exodus block), quads {2: "LOAD"} (a surface, a side set), vertices {3: "FIXED"} (a node set).
struct LabelNames {
  std::map<int, std::string> vertices, quads, hexes;
  [[nodiscard]] bool empty() const { return vertices.empty() && quads.empty() && hexes.empty(); }
};

struct ReadReport {
  std::string format;                                ///< "medit", "vtk", "gmsh", "abaqus", "ovm", "exodus"
  std::map<std::string, std::size_t> skipped;        ///< what was not read, e.g. {"vtk cell type 9 (quad)": 24}
  std::vector<Finding> findings;                     ///< from the reader and from build_hex_mesh
  /// The labels given to sets the file names, e.g. {"element set STEEL": 1, "surface LOAD": 2} (Abaqus).
  std::map<std::string, int> named_labels;
  /// The same names by the kind of entity they label: what writers name their sets by (WriteOptions).
  LabelNames label_names;
  /// The element type the file gives all its hexes, when it names one (Abaqus: "C3D8R"); else empty.
  std::string hex_element_type;
  /// How the file numbers what became each vertex and each hex handle: "node 9" for vertex 8 of an Abaqus
  /// file, "element 1017" for a hex from Gmsh. Valid for the mesh as read, until it is changed.
  FileNumbers vertex_numbers;
  FileNumbers hex_numbers;
  /// Whether those numbers are the file's own ids (Abaqus numbers, Gmsh tags, Exodus ids, VTK's
  /// GlobalNodeId and GlobalElementId) rather than positions: what a writer should keep for an edited mesh.
  bool vertex_numbers_are_ids = false;
  bool hex_numbers_are_ids = false;
};

struct ReadResult {
  HexMesh mesh;
  ReadReport report;
};

struct WriteOptions {
  ProgressCallback progress;
  /// Called with each thing the writer could not keep as given, and what it wrote instead, e.g. a label's
  /// name that the format cannot hold ("... written as LABEL_3"). The file is still written.
  std::function<void(const std::string& message)> warning;
  bool binary = false;  ///< legacy VTK: write BINARY instead of ASCII
  /// For the formats that number their own nodes and elements (Abaqus, Gmsh, Exodus's number maps): the
  /// number of each vertex and hex handle, e.g. a file's as read (ReadReport::vertex_numbers, hex_numbers),
  /// so that a mesh edited in place keeps the numbers of what it kept (handles survive operations).
  /// Entities they do not cover (made since) get the numbers after the largest. Without a noun (the
  /// default), or when the numbers of the live entities are not distinct positive numbers, entities are
  /// numbered 1, 2, ... as the format writes them (and Exodus gets no number maps).
  FileNumbers vertex_numbers;
  FileNumbers hex_numbers;
  /// For the formats that name their sets (Abaqus sets and surfaces, Exodus blocks and sets): the name of
  /// each label, e.g. a file's as read (ReadReport::label_names), so that a step file's `*BOUNDARY FIXED`
  /// still finds its set. A label without a name, or whose name the format cannot hold, is written as
  /// LABEL_n (Abaqus) or block_n, surface_n, nodelist_n (Exodus) as before.
  LabelNames label_names;
  /// For Abaqus: the element type to write the hexes as, e.g. a file's as read (ReadReport::hex_element_type),
  /// when it is an 8-node brick (C3D8 and its variants: C3D8R, C3D8I...); else C3D8.
  std::string hex_element_type;
};

enum class MeshFormat { medit, vtk, vtu, gmsh, abaqus, ovm, exodus };

/// The format for a path's extension (.mesh, .vtk, .vtu, .msh, .inp, .ovm; .exo .e .ex2 .g: Exodus II);
/// throws std::invalid_argument otherwise.
[[nodiscard]] MeshFormat format_for_path(const std::filesystem::path& path);
/// Whether the format can be read (VTU is write-only).
[[nodiscard]] bool can_read(MeshFormat format);

/// Reads a file in the format its extension names. Throws ParseError, or std::runtime_error when the file
/// cannot be opened (a FileError, io/file_error.h, with the errno where the system refused it).
[[nodiscard]] ReadResult read_mesh(const std::filesystem::path& path, const ReadOptions& options = {});
/// Writes a file in the format its extension names. Throws UnrepresentableError (nothing is written: a state
/// the format cannot hold, or a vertex whose coordinates are not finite, which no reader takes) or
/// std::runtime_error when the file cannot be written (a FileError with the errno where the system refused it).
void write_mesh(const std::filesystem::path& path, const HexMesh& mesh, const WriteOptions& options = {});

/// Why a state cannot be stored as vertex lists: each problem names the entities (empty when it can).
/// A vertex-list format holds exactly the states build_hex_mesh rebuilds: every quad on a hex, every edge on
/// a quad, no two quads on the same vertex cycle, no two edges on the same two vertices.
[[nodiscard]] std::vector<std::string> representable_as_vertex_lists(const HexMesh& mesh);

}  // namespace hexdual
