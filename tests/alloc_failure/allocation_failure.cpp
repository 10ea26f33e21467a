// The replaced global allocation functions, and the loop that fails each allocation in turn.
#include "allocation_failure.h"

#include <cstdlib>

namespace {

// The state of the injection. Global because operator new is: this file replaces it for the test
// executable alone.
struct Injection {
  bool armed = false;
  bool failed = false;
  bool persistent = false;  // Shortage::from_then_on
  std::size_t countdown = 0;
};
Injection injection;

bool should_fail() {
  if (!injection.armed) return false;
  if (injection.countdown > 0) {
    --injection.countdown;
    return false;
  }
  injection.armed = injection.persistent;
  injection.failed = true;
  return true;
}

void* allocate(std::size_t size) {
  if (should_fail()) throw std::bad_alloc();
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}

void* allocate_aligned(std::size_t size, std::align_val_t alignment) {
  if (should_fail()) throw std::bad_alloc();
  const auto a = static_cast<std::size_t>(alignment);
  void* p = nullptr;
  if (posix_memalign(&p, a < sizeof(void*) ? sizeof(void*) : a, size == 0 ? 1 : size) == 0) return p;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, std::align_val_t a) { return allocate_aligned(size, a); }
void* operator new[](std::size_t size, std::align_val_t a) { return allocate_aligned(size, a); }
// A caller of the nothrow forms (std::stable_sort's buffer) copes with nullptr by design: never failed here.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return std::malloc(size == 0 ? 1 : size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return std::malloc(size == 0 ? 1 : size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace hexdual::test {
namespace {

int failed_assertions() {
  const ::testing::TestResult& result = *::testing::UnitTest::GetInstance()->current_test_info()->result();
  int failed = 0;
  for (int i = 0; i < result.total_part_count(); ++i) failed += result.GetTestPartResult(i).failed() ? 1 : 0;
  return failed;
}

}  // namespace

void fail_allocation(std::size_t n, Shortage shortage) {
  injection = {.armed = true, .failed = false, .persistent = shortage == Shortage::from_then_on, .countdown = n};
}
void stop_failing_allocations() { injection.armed = false; }
bool allocation_failed() { return injection.failed; }

std::size_t fail_each_allocation_in_turn(const std::function<void()>& attempt,
                                         const std::function<void()>& unchanged, std::size_t limit,
                                         std::size_t stride, Shortage shortage) {
  std::size_t failures = 0;
  for (std::size_t n = 0; n < limit; n += stride, ++failures) {
    fail_allocation(n, shortage);
    try {
      attempt();
    } catch (const std::bad_alloc&) {
      stop_failing_allocations();
      const int failures_before = failed_assertions();
      unchanged();
      if (failed_assertions() != failures_before) {
        ADD_FAILURE() << "after allocation " << n << " failed";
        return failures + 1;
      }
      continue;
    } catch (...) {
      stop_failing_allocations();
      throw;
    }
    stop_failing_allocations();
    EXPECT_FALSE(allocation_failed()) << "allocation " << n << " failed and the attempt swallowed it";
    return failures;
  }
  ADD_FAILURE() << "still failing after " << limit << " allocations";
  return limit;
}

}  // namespace hexdual::test
