#include "mesh_report.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace hexdual::cli {

namespace {

template <class H>
nlohmann::json indices(const std::vector<H>& handles) {
  nlohmann::json list = nlohmann::json::array();
  for (H h : handles) list.push_back(h.index());
  return list;
}

// The file's numbers of the handles, as far as `numbers` covers them.
template <class H>
nlohmann::json file_numbers(const std::vector<H>& handles, const FileNumbers& numbers) {
  nlohmann::json list = nlohmann::json::array();
  for (H h : handles)
    if (numbers.covers(h.index())) list.push_back(numbers.number(h.index()));
  return list;
}

// "node 9, 12" for the handles the numbering covers, at most a few; "" when it says nothing new.
template <class H>
std::string file_numbers_text(const std::vector<H>& handles, const FileNumbers& numbers) {
  if (!numbers_differ_from_handles(numbers)) return "";
  constexpr std::size_t shown = 8;
  std::string text;
  std::size_t listed = 0;
  for (H h : handles) {
    if (!numbers.covers(h.index())) continue;
    if (++listed > shown) return text + ", ...";
    text += fmt::format("{}{}", listed == 1 ? numbers.noun + " " : ", ", numbers.number(h.index()));
  }
  return text;
}

std::vector<Finding> all_findings(const MeshReport& report) {
  std::vector<Finding> findings = report.read.findings;
  findings.insert(findings.end(), report.validation.findings.begin(), report.validation.findings.end());
  return findings;
}

template <class Range, class Label>
std::map<int, std::size_t> label_counts(const Range& handles, Label label_of) {
  std::map<int, std::size_t> counts;
  for (auto h : handles)
    if (const int label = label_of(h); label != 0) ++counts[label];
  return counts;
}

nlohmann::json label_counts_json(const std::map<int, std::size_t>& counts) {
  nlohmann::json result = nlohmann::json::object();
  for (const auto& [label, count] : counts) result[std::to_string(label)] = count;
  return result;
}

// "labels of quads (label: how many): 3: 9 4: 9", the first few labels (the JSON has them all).
std::string label_counts_text(const std::string& what, const std::map<int, std::size_t>& counts) {
  if (counts.empty()) return "";
  constexpr std::size_t shown = 12;
  std::string text = "labels of " + what + " (label: how many):";
  std::size_t listed = 0;
  for (const auto& [label, count] : counts)
    if (++listed <= shown) text += fmt::format(" {}: {}", label, count);
  if (counts.size() > shown) text += fmt::format(" and {} more labels (--json lists them all)", counts.size() - shown);
  return text + "\n";
}

}  // namespace

bool numbers_differ_from_handles(const FileNumbers& numbers) {
  return !numbers.noun.empty() && (!numbers.numbers.empty() || numbers.first != 0);
}

MeshReport make_mesh_report(const ReadResult& read) {
  MeshReport report;
  const HexMesh& mesh = read.mesh;
  const HexTopology& t = mesh.topology();
  report.vertex_labels = label_counts(t.vertices(), [&](VertexHandle v) { return mesh.vertex_label(v); });
  report.quad_labels = label_counts(t.quads(), [&](QuadHandle q) { return mesh.quad_label(q); });
  report.hex_labels = label_counts(t.hexes(), [&](HexHandle h) { return mesh.hex_label(h); });
  if (mesh.has_quad_labels())
    for (QuadHandle q : t.quads()) report.labelled_interior_quads += mesh.quad_label(q) != 0 && !t.is_boundary(q);
  report.validation = validate(read.mesh);
  report.read = read.report;
  report.valid = report.validation.valid && !has_errors(read.report.findings);
  return report;
}

nlohmann::json findings_json(const std::vector<Finding>& findings, const ReadReport& read) {
  nlohmann::json list = nlohmann::json::array();
  for (const Finding& f : findings) {
    list.push_back({{"severity", to_string(f.severity)},
                    {"code", f.code},
                    {"message", f.message},
                    {"vertices", indices(f.vertices)},
                    {"edges", indices(f.edges)},
                    {"quads", indices(f.quads)},
                    {"hexes", indices(f.hexes)},
                    {"file_elements", f.file_elements},
                    {"file_numbers",
                     {{"vertices", file_numbers(f.vertices, read.vertex_numbers)},
                      {"hexes", file_numbers(f.hexes, read.hex_numbers)}}}});
  }
  return list;
}

nlohmann::json mesh_report_json(const MeshReport& report) {
  const MeshStatistics& s = report.validation.statistics;
  nlohmann::json boundary = nlohmann::json::array();
  for (const BoundaryComponentStatistics& b : s.boundary_components)
    boundary.push_back({{"vertices", b.num_vertices},
                        {"edges", b.num_edges},
                        {"quads", b.num_quads},
                        {"euler_characteristic", b.euler_characteristic}});
  nlohmann::json counts = nlohmann::json::object();
  for (const CodeCount& c : report.validation.counts) counts[c.code] = c.count;
  for (const Finding& f : report.read.findings) counts[f.code] = counts.value(f.code, 0) + 1;
  const bool measured = s.quality.num_measured > 0;
  nlohmann::json result = {{"format", report.read.format},
          {"vertices", s.num_vertices},
          {"edges", s.num_edges},
          {"quads", s.num_quads},
          {"hexes", s.num_hexes},
          {"boundary_quads", s.num_boundary_quads},
          {"interior_vertices", s.num_interior_vertices},
          {"components", s.num_components},
          {"euler_characteristic", s.euler_characteristic},
          {"boundary_components", boundary},
          {"parity", s.hex_parity},
          {"valid", report.valid},
          {"scaled_jacobian",  // min and mean null when no hex can be measured (none, or all degenerate)
           {{"min", measured ? nlohmann::json(s.quality.min_scaled_jacobian) : nlohmann::json(nullptr)},
            {"mean", measured ? nlohmann::json(s.quality.mean_scaled_jacobian) : nlohmann::json(nullptr)},
            {"inverted", s.quality.num_inverted},
            {"degenerate", s.quality.num_degenerate}}},
          {"skipped", report.read.skipped},
          {"named_labels", report.read.named_labels},
          {"labels",
           {{"vertices", label_counts_json(report.vertex_labels)},
            {"quads", label_counts_json(report.quad_labels)},
            {"hexes", label_counts_json(report.hex_labels)},
            {"interior_quads", report.labelled_interior_quads}}},
          {"finding_counts", counts},
          {"file_numbers", {{"vertices", report.read.vertex_numbers.noun}, {"hexes", report.read.hex_numbers.noun}}},
          {"findings", findings_json(all_findings(report), report.read)}};
  if (!report.quality.empty()) result["quality"] = quality_json(report.quality);
  return result;
}

std::string named_labels_text(const ReadReport& read) {
  if (read.named_labels.empty()) return "";
  constexpr std::size_t shown = 12;
  std::string text = "labels of named sets:";
  std::size_t listed = 0;
  for (const auto& [name, label] : read.named_labels)
    if (++listed <= shown) text += fmt::format("{} {} = {}", listed == 1 ? "" : ",", name, label);
  if (read.named_labels.size() > shown)
    text += fmt::format(" and {} more (info --json lists them all)", read.named_labels.size() - shown);
  return text + "\n";
}

std::string findings_text(const std::vector<Finding>& findings, const ReadReport& read) {
  std::string text;
  for (const Finding& f : findings) {
    text += fmt::format("{} {}: {}", to_string(f.severity), f.code, f.message);
    const std::string hexes = file_numbers_text(f.hexes, read.hex_numbers);
    const std::string vertices = file_numbers_text(f.vertices, read.vertex_numbers);
    if (!hexes.empty() || !vertices.empty())
      text += fmt::format(" (in the file: {}{}{})", hexes, !hexes.empty() && !vertices.empty() ? "; " : "", vertices);
    text += "\n";
  }
  return text;
}

std::string mesh_report_text(const MeshReport& report) {
  const MeshStatistics& s = report.validation.statistics;
  std::string text;
  text += fmt::format("vertices {}  edges {}  quads {}  hexes {}\n", s.num_vertices, s.num_edges, s.num_quads,
                      s.num_hexes);
  text += fmt::format("boundary quads {}  interior vertices {}\n", s.num_boundary_quads, s.num_interior_vertices);
  text += fmt::format("components {}  euler characteristic {}  parity {}\n", s.num_components,
                      s.euler_characteristic, s.hex_parity);
  for (std::size_t i = 0; i < s.boundary_components.size(); ++i)
    text += fmt::format("boundary component {}: {} quads, euler characteristic {}\n", i,
                        s.boundary_components[i].num_quads, s.boundary_components[i].euler_characteristic);
  const auto value = [&](double v) { return s.quality.num_measured > 0 ? fmt::format("{:.4f}", v) : std::string("-"); };
  text += fmt::format("scaled jacobian min {}  mean {}  inverted {}  degenerate {}\n",
                      value(s.quality.min_scaled_jacobian), value(s.quality.mean_scaled_jacobian), s.quality.num_inverted,
                      s.quality.num_degenerate);
  if (!report.quality.empty()) {
    text += quality_table_text(report.quality);
    for (const MeasureSummary& summary : report.quality)
      if (summary.measure == HexMeasure::scaled_jacobian) text += histogram_text(summary);
  }
  text += label_counts_text("vertices", report.vertex_labels);
  text += label_counts_text("quads", report.quad_labels);
  if (report.labelled_interior_quads > 0)
    text += fmt::format("  of the labelled quads, {} inside the mesh (internal surfaces)\n", report.labelled_interior_quads);
  text += label_counts_text("hexes", report.hex_labels);
  text += named_labels_text(report.read);
  for (const auto& [what, count] : report.read.skipped) text += fmt::format("skipped {} x {}\n", count, what);
  text += fmt::format("valid {}\n", report.valid ? "yes" : "no");
  for (const CodeCount& c : report.validation.counts)
    text += fmt::format("  {} {}: {}\n", to_string(c.severity), c.code, c.count);
  std::map<std::pair<Severity, std::string>, std::size_t> read_counts;  // what reading the file found
  for (const Finding& f : report.read.findings) ++read_counts[{f.severity, f.code}];
  for (const auto& [key, count] : read_counts)
    text += fmt::format("  {} {}: {} (in the file as read)\n", to_string(key.first), key.second, count);
  return text;
}

std::vector<MeasureSummary> summarize_quality(const HexMesh& mesh, std::span<const HexMeasure> measures) {
  std::vector<MeasureSummary> summaries;
  for (HexMeasure measure : measures) summaries.push_back(summarize_measure(mesh, measure));
  return summaries;
}

nlohmann::json quality_json(std::span<const MeasureSummary> summaries) {
  nlohmann::json result = nlohmann::json::object();
  for (const MeasureSummary& m : summaries) {
    const bool any = m.num_measured > 0;
    result[std::string(measure_name(m.measure))] = {
        {"min", any ? nlohmann::json(m.min) : nlohmann::json(nullptr)},
        {"max", any ? nlohmann::json(m.max) : nlohmann::json(nullptr)},
        {"mean", any ? nlohmann::json(m.mean) : nlohmann::json(nullptr)},
        {"measured", m.num_measured},
        {"degenerate", m.num_degenerate},
        {"histogram", {{"low", m.histogram.low}, {"high", m.histogram.high}, {"counts", m.histogram.counts}}}};
  }
  return result;
}

std::string quality_table_text(std::span<const MeasureSummary> summaries) {
  std::string text = fmt::format("{:<16} {:>12} {:>12} {:>12} {:>10}\n", "measure", "min", "mean", "max", "degenerate");
  for (const MeasureSummary& m : summaries) {
    if (m.num_measured == 0) {
      text += fmt::format("{:<16} {:>12} {:>12} {:>12} {:>10}\n", measure_name(m.measure), "-", "-", "-",
                          m.num_degenerate);
      continue;
    }
    text += fmt::format("{:<16} {:>12.6g} {:>12.6g} {:>12.6g} {:>10}\n", measure_name(m.measure), m.min, m.mean, m.max,
                        m.num_degenerate);
  }
  return text;
}

std::string histogram_text(const MeasureSummary& summary) {
  const Histogram& h = summary.histogram;
  const auto first = std::find_if(h.counts.begin(), h.counts.end(), [](std::size_t c) { return c > 0; });
  if (first == h.counts.end()) return {};
  const auto last = std::find_if(h.counts.rbegin(), h.counts.rend(), [](std::size_t c) { return c > 0; }).base();
  const std::size_t largest = *std::max_element(h.counts.begin(), h.counts.end());
  const double width = (h.high - h.low) / static_cast<double>(h.counts.size());
  std::string text = fmt::format("{} histogram:\n", measure_name(summary.measure));
  if (!(width > 0.0))  // every value the same: one line, not an empty interval
    return text + fmt::format("  [{:>8.4g}, {:>8.4g}] {:>9} {}\n", h.low, h.high, *first, std::string(40, '#'));
  for (auto bin = first; bin != last; ++bin) {
    const auto i = static_cast<double>(bin - h.counts.begin());
    const bool is_last = bin + 1 == h.counts.end();
    // 40 characters for the largest bin, at least one for any bin that is not empty.
    const auto bar = static_cast<std::size_t>(std::ceil(40.0 * static_cast<double>(*bin) / static_cast<double>(largest)));
    text += fmt::format("  [{:>8.4g}, {:>8.4g}{} {:>9} {}\n", h.low + i * width, h.low + (i + 1) * width,
                        is_last ? "]" : ")", *bin, std::string(bar, '#'));
  }
  return text;
}

}  // namespace hexdual::cli
