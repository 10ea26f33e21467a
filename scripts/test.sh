#!/usr/bin/env bash
# The whole test suite: installs what is missing, then builds and runs
#   1. the suite under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/),
#   2. the libFuzzer targets (every reader, operation scripts) for a bounded time (build-fuzz/, clang),
#   3. the suite in Release (build/), whose CTest summary is the last thing printed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
jobs=$(nproc)

echo "== 1/3 test suite under ASan + UBSan"
cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=Debug -DHEXDUAL_SANITIZE=ON \
  -DHEXDUAL_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$root/build-asan" -j"$jobs" >/dev/null
(cd "$root/build-asan" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --output-on-failure --no-tests=error -j"$jobs" -LE slow)

echo "== 2/3 fuzzing the readers and operation scripts (bounded)"
CXX=clang++ cmake -S "$root" -B "$root/build-fuzz" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHEXDUAL_BUILD_FUZZERS=ON \
  -DHEXDUAL_BUILD_TESTS=OFF -DHEXDUAL_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$root/build-fuzz" -j"$jobs" >/dev/null
(cd "$root/build-fuzz" && ctest --output-on-failure --no-tests=error -j"$jobs")

echo "== 3/3 test suite (Release)"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j"$jobs" >/dev/null
cd "$root/build"
ctest --output-on-failure --no-tests=error -j"$jobs"
