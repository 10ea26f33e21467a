#include "finding_sink.h"

#include <algorithm>

namespace hexdual::validation {

bool FindingSink::has_errors() const {
  for (const auto& [code, entry] : counts_)
    if (entry.severity == Severity::error) return true;
  return false;
}

void FindingSink::move_into(ValidationReport& report) {
  report.findings = std::move(findings_);
  std::size_t summaries = 0;
  for (auto& [code, entry] : counts_) {
    if (entry.listed < entry.count) {
      Finding summary;
      summary.severity = Severity::info;
      summary.code = "more-findings-not-listed";
      summary.message = std::to_string(entry.count - entry.listed) + " more findings with code " + code +
                        " were not listed (" + std::to_string(entry.count) + " in all)";
      report.findings.push_back(std::move(summary));
      ++summaries;
    }
    report.counts.push_back(std::move(entry));
  }
  counts_.clear();
  if (summaries > 0) {
    report.counts.push_back({"more-findings-not-listed", Severity::info, summaries, summaries});
    std::sort(report.counts.begin(), report.counts.end(),
              [](const CodeCount& a, const CodeCount& b) { return a.code < b.code; });
  }
}

std::string name(VertexHandle v) { return "vertex " + std::to_string(v.index()); }
std::string name(EdgeHandle e) { return "edge " + std::to_string(e.index()); }
std::string name(QuadHandle q) { return "quad " + std::to_string(q.index()); }
std::string name(HexHandle h) { return "hex " + std::to_string(h.index()); }

}  // namespace hexdual::validation
