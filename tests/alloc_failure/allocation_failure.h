// Allocation-failure injection for the tests in this folder: this executable replaces the global operator
// new, so that a test can make exactly one chosen allocation throw std::bad_alloc and check that what was
// running left everything as it was (the all-or-nothing guarantee under the one failure that any call can
// meet). Only this test executable replaces operator new; the library has no such hook.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <functional>
#include <new>

namespace hexdual::test {

/// How long memory stays short once the chosen allocation has failed.
enum class Shortage {
  once,        ///< only that allocation fails
  from_then_on ///< it and every later one fail (until stop_failing_allocations): what rolling back meets
};

/// From now on, the allocation numbered `n` (0 = the next one) throws std::bad_alloc.
void fail_allocation(std::size_t n, Shortage shortage = Shortage::once);
/// No allocation fails (the default).
void stop_failing_allocations();
/// Whether the armed failure has happened since fail_allocation.
[[nodiscard]] bool allocation_failed();

/// Runs `attempt` with allocation 0, 1, 2, ... failing in turn (0, stride, 2 stride, ... for a call that
/// allocates too often to try each), calling `unchanged()` (which asserts that the failed attempt changed
/// nothing) after each failure, until an attempt runs without meeting its failure. Returns the number of
/// failures injected. Any exception other than std::bad_alloc fails the test; so does an attempt that still
/// fails after `limit` allocations.
std::size_t fail_each_allocation_in_turn(const std::function<void()>& attempt,
                                         const std::function<void()>& unchanged, std::size_t limit = 200000,
                                         std::size_t stride = 1, Shortage shortage = Shortage::once);

}  // namespace hexdual::test
