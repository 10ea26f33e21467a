// Abaqus .inp (the input files of Abaqus, also written by Cubit, Gmsh, HyperMesh, ANSA and most FEA
// pre-processors): nodes, 8-node bricks, and the named sets that carry materials and boundary conditions.
//
// Reading:
// - *NODE and *ELEMENT. The bricks (C3D8 and its variants C3D8R, C3D8I, C3D8H..., the heat-transfer and
//   acoustic DC3D8 and AC3D8, and the continuum shell SC8R) are the hexes, in the file's order; the
//   corners are in VTK's order. 4-node elements (S4, S4R, M3D4, SFM3D4, R3D4, CPS4...) are faces: those in
//   a labelled element set label their quads (as Gmsh writes boundary conditions). Every other element
//   type is skipped and counted ("abaqus element type C3D20R"), and so is every keyword that defines no
//   mesh (*MATERIAL, *STEP...).
// - Named sets become labels. Element sets (*ELSET, and ELSET= on *ELEMENT) label hexes; node sets
//   (*NSET, NSET= on *NODE, or the nodes of an element set) label vertices; element-based surfaces
//   (*SURFACE, sides S1-S6) and element sets of 4-node elements label quads. Names follow Abaqus: case and
//   blanks do not count unless quoted; "Part-1-1.Set-1" is the part's Set-1; the part's and the assembly's
//   sets are apart.
//   - A set named LABEL_n (as hexdual writes them) gives label n.
//   - Every other set that labels something gets the smallest unused positive label, in file order:
//     element sets and surfaces in one numbering, node sets in another. ReadReport::named_labels gives the
//     sets whose labels some entity kept, with what they label ("element set STEEL (hexes)").
//   - An entity in several sets takes the label of the smallest set (a material set rather than an
//     all-elements set), of equal ones the later, with one warning; gmsh's sets of its elementary entities
//     (Volume1, Surface2 on *ELEMENT) yield to its physical groups.
//   - Sets marked INTERNAL (Abaqus/CAE's helpers for surfaces) give no label.
// - Abaqus/CAE's parts and assemblies: one part with at most one instance, placed by that instance's
//   translation and rotation. Nodes and set entries at assembly level (reference points) are skipped.
// - *INCLUDE, INPUT=file reads that file's lines in its place, and INPUT= on *NODE, *ELEMENT, *NSET and
//   *ELSET reads their data from that file, through ReadOptions::open_included (read_mesh opens them beside
//   the file read, as Abaqus does from its job's folder, included files' includes too); errors in them name
//   the included file and its line. At most 16 deep and 1000 files.
// - Keywords and parameters may be abbreviated (*ELEM, GEN) and keyword lines continued after a comma.
// - Refused with a ParseError that names the line: several parts or instances, a mesh inside *INSTANCE,
//   cylindrical or spherical node coordinates, and what makes or moves nodes and elements (*SYSTEM, *NGEN,
//   *NFILL, *NCOPY, *NMAP, *ELGEN, *ELCOPY, *PARAMETER...).
//
// Writing: *NODE, one *ELEMENT of type C3D8 (or WriteOptions::hex_element_type, e.g. the C3D8R the file
// gave all its bricks), and one set per label: *NSET for vertex labels, *ELSET for hex
// labels, *SURFACE for quad labels (each face as element and side), named as WriteOptions::label_names
// names the label: bare when Abaqus takes the name so, in double quotes when it has blanks or other signs;
// else (a comma or period, over 80 characters, another set's name) LABEL_n, with a WriteOptions::warning.
// Numbers start at 1, or are WriteOptions' numbers.
#pragma once

#include <iosfwd>
#include <string>
#include <string_view>

#include "hexdual/io/mesh_io.h"

namespace hexdual {

/// Parses `text` (a whole file); `source` names it in errors. Throws ParseError.
[[nodiscard]] ReadResult read_abaqus(std::string_view text, const std::string& source, const ReadOptions& options = {});
/// Writes `mesh`. Throws UnrepresentableError, before writing anything, for a state the format cannot hold.
void write_abaqus(std::ostream& out, const HexMesh& mesh, const WriteOptions& options = {});

}  // namespace hexdual
