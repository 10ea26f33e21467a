// Drawings of a sheet diagram: a standalone SVG picture and a Graphviz DOT graph, both deterministic.
//
// The SVG is width x height for the diagram plus legend_width to its right for the legend. Hex vertices are
// white circles (class="vertex") labelled "h<hex id>", boundary vertices black dots (class="boundary-vertex")
// labelled "q<quad id>"; diagram edges (class="edge") are coloured by the sheet they cross (sheet_colour), and
// several edges between the same two vertices bow apart; boundary segments (class="boundary") are thick black
// lines. Where vertices are close (a sheet of a real mesh), markers, lines and labels shrink with the page
// length of the shortest tenth of the edges (full size from 24 pixels, down to a tenth), and below half size
// the labels are left out; every marker and line keeps its <title>.
// The <title> and the heading name the sheet and its topology (Euler characteristic, boundary loops,
// orientability) and say "layout may overlap: sheet is not a disk" when the layout cannot be planar.
// The DOT graph carries the same labels, colours and (pinned, for neato) positions.
#pragma once

#include <string>

#include "hexdual/dual/sheet_diagram.h"

namespace hexdual {

struct SvgOptions {
  int width = 600;          ///< of the diagram area, pixels
  int height = 600;         ///< of the whole picture, pixels
  int legend_width = 200;   ///< added to the right of the diagram
  bool labels = true;       ///< vertex labels
};

/// A colour "#rrggbb" for a sheet: a 12-colour palette by id, then hues a golden angle apart (the first 1000
/// sheets all get different colours).
[[nodiscard]] std::string sheet_colour(SheetId sheet);

/// The heading: "sheet 3: disk (euler 1, 1 boundary loop, orientable)" and the overlap note if any.
[[nodiscard]] std::string sheet_diagram_title(const SheetDiagram& diagram);

[[nodiscard]] std::string sheet_diagram_svg(const SheetDiagram& diagram, const SvgOptions& options = {});

[[nodiscard]] std::string sheet_diagram_dot(const SheetDiagram& diagram);

}  // namespace hexdual
