// libFuzzer target: read_abaqus must either read a mesh or throw, never crash, hang or read out of bounds.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string_view>

#include "hexdual/io/abaqus.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)hexdual::read_abaqus(text, "fuzz.inp");
  } catch (const hexdual::ParseError&) {
    // The expected way to reject an input.
  } catch (const std::exception&) {
    // Also acceptable; only crashes, hangs and sanitizer reports are failures.
  }
  return 0;
}
