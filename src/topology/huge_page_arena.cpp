#include "hexdual/topology/huge_page_arena.h"

#include <algorithm>
#include <cstdint>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace hexdual {

namespace {

constexpr std::size_t huge_page = std::size_t{2} << 20;
constexpr std::align_val_t block_alignment{huge_page};

}  // namespace

HugePageArena::HugePageArena(std::size_t expected_bytes)
    : next_block_size_(std::max<std::size_t>(expected_bytes, 4096)) {}

HugePageArena::~HugePageArena() {
  for (const Block& block : blocks_) ::operator delete(block.data, block_alignment);
}

void HugePageArena::add_block(std::size_t at_least) {
  const std::size_t size = (std::max(at_least, next_block_size_) + huge_page - 1) / huge_page * huge_page;
  blocks_.reserve(blocks_.size() + 1);  // so that the push below cannot throw and lose the block
  auto* data = static_cast<std::byte*>(::operator new(size, block_alignment));
  blocks_.push_back({data, size});
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  madvise(data, size, MADV_HUGEPAGE);  // a hint: a kernel that refuses it changes nothing
#endif
  next_ = data;
  left_ = size;
  reserved_ += size;
  next_block_size_ = 2 * size;
}

void* HugePageArena::do_allocate(std::size_t bytes, std::size_t alignment) {
  const auto address = reinterpret_cast<std::uintptr_t>(next_);
  const std::size_t padding = (alignment - address % alignment) % alignment;
  if (next_ == nullptr || padding + bytes > left_) {
    add_block(bytes + alignment);
    return do_allocate(bytes, alignment);
  }
  std::byte* result = next_ + padding;
  next_ = result + bytes;
  left_ -= padding + bytes;
  return result;
}

}  // namespace hexdual
