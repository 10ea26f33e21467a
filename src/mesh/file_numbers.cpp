#include "hexdual/mesh/file_numbers.h"

namespace hexdual {

FileNumbers without_a_list_if_consecutive(FileNumbers numbers) {
  if (numbers.numbers.empty()) return numbers;
  const std::uint64_t first = numbers.numbers.front();
  for (std::size_t i = 0; i < numbers.numbers.size(); ++i)
    if (numbers.numbers[i] != first + i) return numbers;
  return {std::move(numbers.noun), first, {}};
}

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
