// ProgressCallback: how long work in the library (reading a big file, untangling, smoothing) reports how far
// it has got. The library never prints; the CLI turns these calls into a progress line on a terminal.
#pragma once

#include <functional>

namespace hexdual {

/// Called now and then with the fraction of the work done, in [0, 1].
using ProgressCallback = std::function<void(double fraction)>;

}  // namespace hexdual
