// libFuzzer target: read_ovm must either read a mesh or throw, never crash, hang or read out of bounds.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string_view>

#include "hexdual/io/ovm.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)hexdual::read_ovm(text, "fuzz.ovm");
  } catch (const std::exception&) {
    // Rejecting the input is fine; only crashes and sanitizer reports are failures.
  }
  return 0;
}
