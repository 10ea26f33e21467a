#include "hexdual/mesh/file_numbers.h"

#include <algorithm>

namespace hexdual {

FileNumbers without_a_list_if_consecutive(FileNumbers numbers, std::size_t count) {
  if (numbers.numbers.empty()) {
    numbers.count = std::min(numbers.count, count);
    return numbers;
  }
  const std::uint64_t first = numbers.numbers.front();
  for (std::size_t i = 0; i < numbers.numbers.size(); ++i)
    if (numbers.numbers[i] != first + i) return numbers;
  return {std::move(numbers.noun), first, {}, numbers.numbers.size(), numbers.retired};
}

FileNumbers without(const FileNumbers& numbers, std::size_t count, const std::vector<std::size_t>& left_out) {
  if (left_out.empty()) return numbers;
  FileNumbers kept{numbers.noun, 0, {}, FileNumbers{}.count, numbers.retired};
  kept.numbers.reserve(count - left_out.size());
  auto next_left_out = left_out.begin();
  for (std::size_t i = 0; i < count; ++i) {
    if (next_left_out != left_out.end() && *next_left_out == i) {
      ++next_left_out;
      kept.retired = std::max(kept.retired, numbers.number(i));
      continue;
    }
    kept.numbers.push_back(numbers.number(i));
  }
  return kept;
}

void carry_numbers_to_successors(FileNumbers& numbers, std::span<const std::pair<HexHandle, HexHandle>> replaced) {
  if (numbers.noun.empty() || replaced.empty()) return;
  std::size_t size = numbers.numbers.size();
  for (const auto& [old, now] : replaced) size = std::max<std::size_t>(size, std::size_t{now.index()} + 1);
  if (numbers.numbers.empty()) {
    // The list keeps giving first + i to the entities the numbers covered, and none to those made since.
    numbers.numbers.reserve(size);
    for (std::size_t i = 0; i < size; ++i) numbers.numbers.push_back(i < numbers.count ? numbers.first + i : FileNumbers::none);
  } else {
    numbers.numbers.resize(size, FileNumbers::none);
  }
  // All predecessors are read before any successor is written: a successor's slot is a new one, but a
  // chain within one edit must not see a number written by it.
  std::vector<std::uint64_t> handed_on;
  handed_on.reserve(replaced.size());
  for (const auto& [old, now] : replaced) handed_on.push_back(numbers.covers(old.index()) ? numbers.number(old.index()) : FileNumbers::none);
  for (std::size_t i = 0; i < replaced.size(); ++i) numbers.numbers[replaced[i].second.index()] = handed_on[i];
}

}  // namespace hexdual
