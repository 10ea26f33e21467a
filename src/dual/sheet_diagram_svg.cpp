// SVG and DOT drawings of a sheet diagram.
#include "hexdual/dual/sheet_diagram_svg.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string_view>
#include <utility>

namespace hexdual {

std::string sheet_colour(SheetId sheet) {
  static constexpr std::array<const char*, 12> palette{"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                                                       "#9467bd", "#8c564b", "#e377c2", "#17becf",
                                                       "#bcbd22", "#7f7f7f", "#393b79", "#ad494a"};
  if (!sheet.is_valid()) return "#000000";
  if (sheet.index() < palette.size()) return palette[sheet.index()];
  // Past the palette: hues a golden angle apart, so that no two sheets share a colour and neighbours in
  // numbering differ clearly; saturation and lightness alternate in three steps.
  const double hue = std::fmod(37.0 + 137.50776405 * sheet.index(), 360.0);
  const double saturation = 0.55 + 0.15 * (sheet.index() % 3), lightness = 0.38 + 0.08 * ((sheet.index() / 3) % 3);
  const double chroma = (1 - std::abs(2 * lightness - 1)) * saturation;
  const double x = chroma * (1 - std::abs(std::fmod(hue / 60.0, 2.0) - 1));
  const int sector = static_cast<int>(hue / 60.0);
  const std::array<std::array<double, 3>, 6> rgb{{{chroma, x, 0}, {x, chroma, 0}, {0, chroma, x},
                                                   {0, x, chroma}, {x, 0, chroma}, {chroma, 0, x}}};
  const auto channel = [&](int i) {
    return static_cast<int>(std::lround(255 * (rgb[std::min(sector, 5)][i] + lightness - chroma / 2)));
  };
  return fmt::format("#{:02x}{:02x}{:02x}", channel(0), channel(1), channel(2));
}

namespace {

constexpr std::string_view overlap_note = "layout may overlap: sheet is not a disk";

std::string topology_heading(const SheetDiagram& diagram) {
  const std::size_t loops = diagram.boundary_loops.size();
  std::string title = fmt::format("sheet {}: {} (euler {}, {} boundary loop{}, {}{})", diagram.sheet.index(),
                                  diagram.topology_name(), diagram.euler_characteristic(), loops,
                                  loops == 1 ? "" : "s", diagram.orientable ? "orientable" : "non-orientable",
                                  diagram.self_intersecting ? ", self-intersecting" : "");
  return title;
}

}  // namespace

std::string sheet_diagram_title(const SheetDiagram& diagram) {
  std::string title = topology_heading(diagram);
  if (diagram.layout_may_overlap) title += fmt::format("; {}", overlap_note);
  return title;
}

namespace {

std::string vertex_label(const DiagramVertex& v) {
  return v.kind == DiagramVertexKind::hex ? fmt::format("h{}", v.hex.index()) : fmt::format("q{}", v.quad.index());
}

std::string counted(std::size_t n, std::string_view one, std::string_view many) {
  return fmt::format("{} {}", n, n == 1 ? one : many);
}

std::string counts_line(const SheetDiagram& d) {
  return fmt::format("{}, {}, {}, {}, {}", counted(d.num_hex_vertices(), "hex vertex", "hex vertices"),
                     counted(d.num_boundary_vertices(), "boundary vertex", "boundary vertices"),
                     counted(d.edges.size(), "edge", "edges"),
                     counted(d.boundary.size(), "boundary segment", "boundary segments"),
                     counted(d.faces.size(), "face", "faces"));
}

// Maps layout coordinates (y up) into the diagram area of the picture (y down), keeping the aspect ratio.
class Viewport {
 public:
  Viewport(const std::vector<Vec2>& positions, double left, double top, double right, double bottom) {
    Vec2 low(-1, -1);
    Vec2 high(1, 1);
    if (!positions.empty()) {
      low = high = positions.front();
      for (const Vec2& p : positions) {
        low = low.cwiseMin(p);
        high = high.cwiseMax(p);
      }
    }
    const Vec2 extent = (high - low).cwiseMax(1e-9);
    scale_ = std::min((right - left) / extent.x(), (bottom - top) / extent.y());
    if (high.x() - low.x() < 1e-9 && high.y() - low.y() < 1e-9) scale_ = 1;
    centre_ = (low + high) / 2;
    target_ = Vec2((left + right) / 2, (top + bottom) / 2);
  }
  [[nodiscard]] Vec2 operator()(const Vec2& p) const {
    const Vec2 d = (p - centre_) * scale_;
    return {target_.x() + d.x(), target_.y() - d.y()};
  }
  [[nodiscard]] const Vec2& centre_on_page() const { return target_; }

 private:
  double scale_ = 1;
  Vec2 centre_ = Vec2::Zero();
  Vec2 target_ = Vec2::Zero();
};

class SvgWriter {
 public:
  SvgWriter(const SheetDiagram& diagram, const SvgOptions& options)
      : d_(diagram),
        o_(options),
        view_(diagram.positions, margin, top_margin, options.width - margin, options.height - margin) {
    for (const Vec2& p : diagram.positions) page_.push_back(view_(p));
    scale_ = marker_scale();
  }

  std::string write() {
    header();
    boundary_segments();
    diagram_edges();
    vertices();
    if (o_.labels && scale_ >= smallest_labelled_scale) labels();
    legend();
    out("</svg>\n");
    return std::move(text_);
  }

 private:
  static constexpr double margin = 40;
  static constexpr double top_margin = 80;
  static constexpr double hex_radius = 9;
  static constexpr double boundary_radius = 5;
  static constexpr double row_height = 20;
  // Markers, lines and labels are drawn at full size while the vertices are this far apart on the page.
  static constexpr double full_size_spacing = 24;
  // Below this scale labels would be smaller than about 5 px: they are left out (the <title>s name every
  // vertex and edge).
  static constexpr double smallest_labelled_scale = 0.5;

  // How much to shrink markers, lines and labels so that they do not cover each other: the page length of
  // the shortest tenth of the edges and boundary segments over full_size_spacing, at most 1, at least
  // 0.1 (a dense sheet of a real mesh has vertices under a pixel apart in a 600-pixel picture).
  [[nodiscard]] double marker_scale() const {
    std::vector<double> lengths;
    for (const DiagramEdge& e : d_.edges)
      if (e.a != e.b) lengths.push_back((at(e.a) - at(e.b)).norm());
    for (const BoundarySegment& b : d_.boundary)
      if (b.a != b.b) lengths.push_back((at(b.a) - at(b.b)).norm());
    if (lengths.empty()) return 1.0;
    const auto tenth = lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 10);
    std::nth_element(lengths.begin(), tenth, lengths.end());
    return std::clamp(*tenth / full_size_spacing, 0.1, 1.0);
  }

  template <class... Args>
  void out(fmt::format_string<Args...> format, Args&&... args) {
    fmt::format_to(std::back_inserter(text_), format, std::forward<Args>(args)...);
  }

  const Vec2& at(int v) const { return page_[static_cast<std::size_t>(v)]; }

  void header() {
    const int total_width = o_.width + o_.legend_width;
    const std::string title = sheet_diagram_title(d_);
    out("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
        "font-family=\"sans-serif\">\n",
        total_width, o_.height);
    out("<title>{}</title>\n", title);
    out("<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"white\"/>\n", total_width, o_.height);
    out("<text class=\"title\" x=\"12\" y=\"24\" font-size=\"15\" font-weight=\"bold\">{}</text>\n",
        topology_heading(d_));
    out("<text class=\"subtitle\" x=\"12\" y=\"44\" font-size=\"12\" fill=\"#444444\">{}</text>\n", counts_line(d_));
    if (d_.layout_may_overlap) {
      out("<text class=\"warning\" x=\"12\" y=\"62\" font-size=\"12\" fill=\"#b00000\">{}</text>\n", overlap_note);
    }
  }

  void boundary_segments() {
    out("<g class=\"boundaries\">\n");
    for (const BoundarySegment& s : d_.boundary) {
      out("<line class=\"boundary\" x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"black\" "
          "stroke-width=\"{:.3g}\" stroke-linecap=\"round\"><title>boundary edge e{}</title></line>\n",
          at(s.a).x(), at(s.a).y(), at(s.b).x(), at(s.b).y(), 4 * scale_, s.edge.index());
    }
    out("</g>\n");
  }

  // Edges between the same two vertices bow apart symmetrically, in the order the sheet's faces give them:
  // two that bound a face of their own (a 2-gon) are drawn next to each other, so that the cyclic order of
  // the crossings at a hex is the hex's own and a chord goes straight through it (review: in quad-id order,
  // a pillow's parallel crossings made a chord look tangent to the loop it crosses). A loop is drawn as a
  // small teardrop.
  void diagram_edges() {
    std::map<std::pair<int, int>, std::vector<int>> by_ends;
    for (std::size_t i = 0; i < d_.edges.size(); ++i) {
      const DiagramEdge& e = d_.edges[i];
      by_ends[{std::min(e.a, e.b), std::max(e.a, e.b)}].push_back(static_cast<int>(i));
    }
    std::vector<std::vector<int>> faces_of(d_.edges.size());
    for (std::size_t f = 0; f < d_.faces.size(); ++f)
      for (int e : d_.faces[f].edges) faces_of[static_cast<std::size_t>(e)].push_back(static_cast<int>(f));
    out("<g class=\"edges\">\n");
    for (auto& [ends, group] : by_ends) {
      if (ends.first != ends.second && group.size() > 1) group = in_face_order(ends, group, faces_of);
      for (std::size_t k = 0; k < group.size(); ++k) {
        double offset = (static_cast<double>(k) - static_cast<double>(group.size() - 1) / 2) * 22 * scale_;
        const DiagramEdge& e = d_.edges[static_cast<std::size_t>(group[k])];
        if (e.a != ends.first) offset = -offset;  // edge() bows to the left of its own a -> b
        edge(e, offset, static_cast<int>(k));
      }
    }
    out("</g>\n");
  }

  // The parallel edges of `group` (between ends.first and ends.second) as a chain in which neighbours bound a
  // face that has no other vertex, from the right of the line first -> second (negative offsets) to its left
  // (positive: the side edge() bows to); as given when the faces do not make one chain.
  std::vector<int> in_face_order(const std::pair<int, int>& ends, const std::vector<int>& group,
                                 const std::vector<std::vector<int>>& faces_of) const {
    const auto between_ends = [&](int f) {
      const auto& vertices = d_.faces[static_cast<std::size_t>(f)].vertices;
      return std::all_of(vertices.begin(), vertices.end(), [&](int v) { return v == ends.first || v == ends.second; });
    };
    std::map<int, std::vector<int>> neighbours;  // group edge -> group edges sharing a face with no other vertex
    for (int e : group)
      for (int f : faces_of[static_cast<std::size_t>(e)])
        if (between_ends(f))
          for (int other : d_.faces[static_cast<std::size_t>(f)].edges)
            if (other != e && std::find(group.begin(), group.end(), other) != group.end()) neighbours[e].push_back(other);
    int start = group.front();
    for (int e : group)
      if (neighbours[e].size() < 2) {
        start = e;
        break;
      }
    std::vector<int> chain{start};
    while (chain.size() < group.size()) {
      int next = -1;
      for (int candidate : neighbours[chain.back()])
        if (std::find(chain.begin(), chain.end(), candidate) == chain.end()) next = candidate;
      if (next < 0) break;
      chain.push_back(next);
    }
    if (chain.size() < group.size()) return group;  // not one chain: the faces do not order them
    // Offsets grow along the chain: it runs from right to left, its first edge's other face to the right.
    const Vec2 a = at(ends.first), along = at(ends.second) - a;
    const auto side_of = [&](int e) {
      for (int f : faces_of[static_cast<std::size_t>(e)]) {
        if (between_ends(f)) continue;
        Vec2 sum = Vec2::Zero();
        int count = 0;
        for (int v : d_.faces[static_cast<std::size_t>(f)].vertices)
          if (v != ends.first && v != ends.second) {
            sum += at(v);
            ++count;
          }
        const Vec2 to = sum / count - a;
        return along.x() * to.y() - along.y() * to.x();  // > 0: left of first -> second on the page
      }
      return 0.0;
    };
    if (side_of(chain.front()) > side_of(chain.back())) std::reverse(chain.begin(), chain.end());
    return chain;
  }

  void edge(const DiagramEdge& e, double offset, int index_in_group) {
    const std::string style =
        fmt::format("stroke=\"{}\" stroke-width=\"{:.3g}\" fill=\"none\"", sheet_colour(e.crossing_sheet), 2.5 * scale_);
    const std::string tip = fmt::format("<title>q{}: crosses sheet {}, chord {}</title>", e.quad.index(),
                                        e.crossing_sheet.index(), e.chord.index());
    const Vec2& a = at(e.a);
    const Vec2& b = at(e.b);
    if (e.a == e.b) {
      const double size = (18 + 8 * index_in_group) * scale_;
      out("<path class=\"edge\" d=\"M {:.2f} {:.2f} C {:.2f} {:.2f} {:.2f} {:.2f} {:.2f} {:.2f}\" {}>{}</path>\n", a.x(),
          a.y(), a.x() - size, a.y() - 2 * size, a.x() + size, a.y() - 2 * size, a.x(), a.y(), style, tip);
    } else if (offset == 0) {
      out("<line class=\"edge\" x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" {}>{}</line>\n", a.x(), a.y(),
          b.x(), b.y(), style, tip);
    } else {
      const Vec2 along = (b - a).normalized();
      const Vec2 control = (a + b) / 2 + 2 * offset * Vec2(-along.y(), along.x());
      out("<path class=\"edge\" d=\"M {:.2f} {:.2f} Q {:.2f} {:.2f} {:.2f} {:.2f}\" {}>{}</path>\n", a.x(), a.y(),
          control.x(), control.y(), b.x(), b.y(), style, tip);
    }
  }

  void vertices() {
    out("<g class=\"vertices\">\n");
    for (std::size_t i = 0; i < d_.vertices.size(); ++i) {
      const DiagramVertex& v = d_.vertices[i];
      const Vec2& p = page_[i];
      if (v.kind == DiagramVertexKind::hex) {
        out("<circle class=\"vertex\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.3g}\" fill=\"white\" stroke=\"black\" "
            "stroke-width=\"{:.3g}\"><title>hex {}, direction {}</title></circle>\n",
            p.x(), p.y(), hex_radius * scale_, 1.5 * scale_, v.hex.index(), "xyz"[v.direction]);
      } else {
        out("<circle class=\"boundary-vertex\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.3g}\" fill=\"black\"><title>boundary "
            "quad {}</title></circle>\n",
            p.x(), p.y(), boundary_radius * scale_, v.quad.index());
      }
    }
    out("</g>\n");
  }

  // Hex labels up and to the right; boundary labels pushed outward from the picture's centre.
  void labels() {
    out("<g class=\"labels\" font-size=\"{:.3g}\">\n", 11 * scale_);
    for (std::size_t i = 0; i < d_.vertices.size(); ++i) {
      const DiagramVertex& v = d_.vertices[i];
      Vec2 p = page_[i] + Vec2(hex_radius * scale_ + 1, -hex_radius * scale_ - 1);
      std::string anchor = "start";
      if (v.kind == DiagramVertexKind::boundary_quad) {
        Vec2 outward = page_[i] - view_.centre_on_page();
        outward = outward.norm() > 1e-9 ? outward.normalized() : Vec2(0, -1);
        p = page_[i] + 16 * scale_ * outward + Vec2(0, 4 * scale_);
        anchor = outward.x() < -0.3 ? "end" : outward.x() > 0.3 ? "start" : "middle";
      }
      out("<text class=\"label\" x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"{}\">{}</text>\n", p.x(), p.y(), anchor,
          vertex_label(v));
    }
    out("</g>\n");
  }

  void legend_row(double y, const std::string& sample, const std::string& text) {
    out("{}\n<text x=\"{}\" y=\"{:.1f}\" font-size=\"12\">{}</text>\n", sample, o_.width + 40, y + 4, text);
  }

  void legend() {
    std::map<std::uint32_t, int> crossing_counts;
    for (const DiagramEdge& e : d_.edges) ++crossing_counts[e.crossing_sheet.index()];
    const double x = o_.width;
    double y = top_margin;
    out("<g class=\"legend\">\n<text x=\"{}\" y=\"{:.1f}\" font-size=\"13\" font-weight=\"bold\">crossing sheets</text>\n",
        x, y - 16);
    const int room = static_cast<int>((o_.height - top_margin - 4 * row_height) / row_height);
    int shown = 0;
    for (const auto& [sheet, count] : crossing_counts) {
      if (shown == room - 1 && static_cast<int>(crossing_counts.size()) > room) {
        legend_row(y, "", fmt::format("... and {} more", crossing_counts.size() - static_cast<std::size_t>(shown)));
        y += row_height;
        break;
      }
      const std::string sample = fmt::format("<line class=\"legend-sheet\" x1=\"{}\" y1=\"{:.1f}\" x2=\"{}\" y2=\"{:.1f}\" "
                                             "stroke=\"{}\" stroke-width=\"4\"/>",
                                             x + 4, y, x + 32, y, sheet_colour(SheetId(sheet)));
      legend_row(y, sample, fmt::format("sheet {} ({} edge{})", sheet, count, count == 1 ? "" : "s"));
      y += row_height;
      ++shown;
    }
    y += row_height / 2;
    legend_row(y, fmt::format("<line x1=\"{}\" y1=\"{:.1f}\" x2=\"{}\" y2=\"{:.1f}\" stroke=\"black\" stroke-width=\"4\"/>",
                              x + 4, y, x + 32, y),
               "boundary edge");
    y += row_height;
    legend_row(y, fmt::format("<circle cx=\"{}\" cy=\"{:.1f}\" r=\"7\" fill=\"white\" stroke=\"black\"/>", x + 18, y),
               "hex (h id)");
    y += row_height;
    legend_row(y, fmt::format("<circle cx=\"{}\" cy=\"{:.1f}\" r=\"5\" fill=\"black\"/>", x + 18, y),
               "boundary quad (q id)");
    out("</g>\n");
  }

  const SheetDiagram& d_;
  const SvgOptions& o_;
  Viewport view_;
  std::vector<Vec2> page_;
  double scale_ = 1.0;  ///< marker_scale()
  std::string text_;
};

}  // namespace

std::string sheet_diagram_svg(const SheetDiagram& diagram, const SvgOptions& options) {
  return SvgWriter(diagram, options).write();
}

std::string sheet_diagram_dot(const SheetDiagram& diagram) {
  std::string text;
  auto to = std::back_inserter(text);
  fmt::format_to(to, "graph \"sheet_{}\" {{\n  label=\"{}\";\n  labelloc=t;\n  layout=neato;\n",
                 diagram.sheet.index(), sheet_diagram_title(diagram));
  fmt::format_to(to, "  node [fontsize=10, width=0.3, fixedsize=true];\n");
  for (std::size_t i = 0; i < diagram.vertices.size(); ++i) {
    const DiagramVertex& v = diagram.vertices[i];
    const Vec2 p = diagram.positions[i] * 4;  // inches
    const char* shape = v.kind == DiagramVertexKind::hex ? "shape=circle" : "shape=point, xlabel=\"" ;
    if (v.kind == DiagramVertexKind::hex) {
      fmt::format_to(to, "  v{} [{}, label=\"{}\", pos=\"{:.4f},{:.4f}!\"];\n", i, shape, vertex_label(v), p.x(), p.y());
    } else {
      fmt::format_to(to, "  v{} [{}{}\", width=0.12, pos=\"{:.4f},{:.4f}!\"];\n", i, shape, vertex_label(v), p.x(), p.y());
    }
  }
  for (const DiagramEdge& e : diagram.edges) {
    fmt::format_to(to, "  v{} -- v{} [color=\"{}\", penwidth=2, tooltip=\"q{} crosses sheet {}\"];\n", e.a, e.b,
                   sheet_colour(e.crossing_sheet), e.quad.index(), e.crossing_sheet.index());
  }
  for (const BoundarySegment& s : diagram.boundary) {
    fmt::format_to(to, "  v{} -- v{} [color=\"black\", penwidth=4, tooltip=\"boundary edge e{}\"];\n", s.a, s.b,
                   s.edge.index());
  }
  text += "}\n";
  return text;
}

}  // namespace hexdual
