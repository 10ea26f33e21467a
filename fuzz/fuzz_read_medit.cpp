// libFuzzer target: read_medit must either read a mesh or throw, never crash, hang or read out of bounds.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string_view>

#include "hexdual/io/medit.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)hexdual::read_medit(text, "fuzz.medit");
  } catch (const hexdual::ParseError&) {
    // The expected way to reject an input.
  } catch (const std::exception&) {
    // Also acceptable; only crashes, hangs and sanitizer reports are failures.
  }
  return 0;
}
