// make_room: lets a std::vector take more elements without allocating, growing its capacity geometrically
// as push_back would.
//
// An edit that appends to several arrays calls it for each of them first: every allocation, and so every
// std::bad_alloc, then comes before the first change, and the edit is all-or-nothing even when memory runs
// out.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace hexdual {

template <class T, class Allocator>
void make_room(std::vector<T, Allocator>& v, std::size_t extra) {
  const std::size_t needed = v.size() + extra;
  if (needed > v.capacity()) v.reserve(std::max(needed, 2 * v.capacity()));
}

}  // namespace hexdual
