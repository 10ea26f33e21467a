// HugePageArena: a memory resource for many lists built at once, e.g. every sheet's and chord's lists of a
// HexDual. It takes memory from the system in a few big blocks, each advised to use huge pages, and hands it
// out in order; deallocate does nothing, everything is released when the arena is destroyed.
//
// Why: a million-hex mesh has some 60,000 such lists. Allocated one by one from the heap, their 100 MB are
// first touched a 4 KiB page at a time, and on a virtual machine those page faults cost more than filling
// the lists (bench/dual_bench: BM_FreshVectors). A few huge-page blocks take a few hundred faults.
// Use it through std::pmr containers; a container that outlives the arena is an error.
#pragma once

#include <cstddef>
#include <memory_resource>
#include <vector>

namespace hexdual {

class HugePageArena final : public std::pmr::memory_resource {
 public:
  /// `expected_bytes`: the size of the first block (later blocks double in size).
  explicit HugePageArena(std::size_t expected_bytes);
  ~HugePageArena() override;
  HugePageArena(const HugePageArena&) = delete;
  HugePageArena& operator=(const HugePageArena&) = delete;

  /// Bytes taken from the system so far.
  [[nodiscard]] std::size_t reserved_bytes() const { return reserved_; }

 private:
  struct Block {
    std::byte* data;
    std::size_t size;
  };

  void* do_allocate(std::size_t bytes, std::size_t alignment) override;
  void do_deallocate(void* /*p*/, std::size_t /*bytes*/, std::size_t /*alignment*/) override {}
  [[nodiscard]] bool do_is_equal(const std::pmr::memory_resource& other) const noexcept override {
    return this == &other;
  }
  void add_block(std::size_t at_least);

  std::vector<Block> blocks_;
  std::byte* next_ = nullptr;  // the unused rest of the last block
  std::size_t left_ = 0;
  std::size_t next_block_size_;
  std::size_t reserved_ = 0;
};

}  // namespace hexdual
