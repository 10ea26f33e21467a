// OperationError: a dual operation's precondition failed. The mesh is unchanged when it is thrown.
//
// what() reads "OPERATION: PRECONDITION: message naming the entities", e.g.
// "face-shrink: quad-interior: quad 12 is not between two hexes" (the precondition as it must hold).
#pragma once

#include <stdexcept>
#include <string>

namespace hexdual {

/// An entity as messages name it: entity_name("quad", q) is "quad 12".
template <class Handle>
[[nodiscard]] std::string entity_name(const char* kind, Handle h) {
  return std::string(kind) + " " + std::to_string(h.index());
}

class OperationError : public std::runtime_error {
 public:
  OperationError(std::string operation, std::string precondition, const std::string& message)
      : std::runtime_error(operation + ": " + precondition + ": " + message),
        operation_(std::move(operation)),
        precondition_(std::move(precondition)) {}
  [[nodiscard]] const std::string& operation() const { return operation_; }
  /// A stable kebab-case name of the precondition that failed.
  [[nodiscard]] const std::string& precondition() const { return precondition_; }

 private:
  std::string operation_;
  std::string precondition_;
};

}  // namespace hexdual
