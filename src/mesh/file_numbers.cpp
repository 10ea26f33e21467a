#include "hexdual/mesh/file_numbers.h"

namespace hexdual {

FileNumbers without(const FileNumbers& numbers, std::size_t count, const std::vector<std::size_t>& left_out) {
  if (left_out.empty()) return numbers;
  FileNumbers kept{numbers.noun, 0, {}};
  kept.numbers.reserve(count - left_out.size());
  auto next_left_out = left_out.begin();
  for (std::size_t i = 0; i < count; ++i) {
    if (next_left_out != left_out.end() && *next_left_out == i) {
      ++next_left_out;
      continue;
    }
    kept.numbers.push_back(numbers.number(i));
  }
  return kept;
}

}  // namespace hexdual
