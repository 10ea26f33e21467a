// FindingSink (internal to validate): collects findings with a cap per code and exact counts per code.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "hexdual/mesh/finding.h"
#include "hexdual/validate/validate.h"

namespace hexdual::validation {

class FindingSink {
 public:
  explicit FindingSink(std::size_t max_per_code) : max_per_code_(max_per_code) {}

  /// Counts one finding under `code`; builds it with `fill(Finding&)` only when it will be listed.
  template <class Fill>
  void report(const std::string& code, Severity severity, Fill&& fill) {
    CodeCount& entry = counts_[code];
    if (entry.count == 0) {
      entry.code = code;
      entry.severity = severity;
    }
    ++entry.count;
    if (entry.listed >= max_per_code_) return;
    ++entry.listed;
    Finding finding;
    finding.code = code;
    finding.severity = severity;
    fill(finding);
    findings_.push_back(std::move(finding));
  }

  /// Counts a finding made elsewhere, keeping it when its code has room.
  void add(const Finding& finding) {
    report(finding.code, finding.severity, [&](Finding& f) { f = finding; });
  }

  [[nodiscard]] bool has_errors() const;

  /// Moves the findings (plus one summary per code that was cut short) and the counts into the report.
  void move_into(ValidationReport& report);

 private:
  std::size_t max_per_code_;
  std::map<std::string, CodeCount> counts_;  // a handful of codes, not one entry per entity
  std::vector<Finding> findings_;
};

// Names of entities for messages: "vertex 12", "hex 3".
std::string name(VertexHandle v);
std::string name(EdgeHandle e);
std::string name(QuadHandle q);
std::string name(HexHandle h);

}  // namespace hexdual::validation
