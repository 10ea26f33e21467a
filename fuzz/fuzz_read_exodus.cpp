// libFuzzer target: read_exodus (libnetcdf under it) must either read a mesh or throw, never crash, hang,
// allocate for counts the data does not back, or read out of bounds.
//
// Inputs with HDF5's signature (netCDF-4 files) are left out: HDF5 1.10.8 itself, which parses them and
// which hexdual cannot check beforehand, hangs on some mutated files (see
// tests/io/data/exodus_libnetcdf_crashes/README.md). Classic, 64-bit-offset and CDF-5 files are fuzzed
// through libnetcdf's own parser, behind the reader's header check.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string_view>

#include "hexdual/io/exodus.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (bytes.starts_with(std::string_view("\x89HDF\r\n\x1a\n", 8))) return 0;
  try {
    (void)hexdual::read_exodus(bytes, "fuzz.exo");
  } catch (const hexdual::ParseError&) {
    // The expected way to reject an input.
  } catch (const std::exception&) {
    // Also acceptable; only crashes, hangs and sanitizer reports are failures.
  }
  return 0;
}
