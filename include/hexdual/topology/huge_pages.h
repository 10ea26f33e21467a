// reserve_with_huge_pages: std::vector::reserve, plus a hint to the kernel to back the new buffer with huge
// pages.
//
// Building a mesh of a million hexes fills about half a gigabyte of fresh memory. On Linux the first touch
// of every 4 KiB page of it is a page fault, and on a virtual machine those faults took longer than the
// building itself (bench/io_bench, reading a 1M-hex .mesh: 2.3 to 2.6 s of CPU, 1.2 to 1.3 s with the
// topology's, the mesh's, the reader's and build_hex_mesh's big buffers reserved this way). The hint
// (madvise MADV_HUGEPAGE, which transparent huge pages honour in their default "madvise" mode) is given only
// for buffers of several MiB that have not been touched yet; a kernel that refuses it changes nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace hexdual {

template <class T, class Allocator>
void reserve_with_huge_pages(std::vector<T, Allocator>& v, std::size_t n) {
  const bool fresh = v.capacity() < n;  // reserve allocates a new, untouched buffer
  v.reserve(n);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t page = 4096;
  constexpr std::uintptr_t worth_it = std::uintptr_t{4} << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(v.data() + v.size()) + page - 1) & ~(page - 1);
  const auto end = reinterpret_cast<std::uintptr_t>(v.data() + v.capacity()) & ~(page - 1);
  if (fresh && end > begin + worth_it) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
}

}  // namespace hexdual
