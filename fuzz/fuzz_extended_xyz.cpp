// libFuzzer target: the extended XYZ reader (docs/reliability.md). The input is the file's text,
// read through the stream overload in double (seekable and not) and long double; see round_trip.hpp for what is
// checked of an accepted input.
#include "round_trip.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  jampack_fuzz::check_input<double>(
      input, [](std::istream& t) { return jampack::parse_extended_xyz<double>(t, "fuzz.xyz"); },
      [](const auto& r) { return jampack::extended_xyz_text(r); }, true);
  jampack_fuzz::check_input<long double>(
      input, [](std::istream& t) { return jampack::parse_extended_xyz<long double>(t, "fuzz.xyz"); },
      [](const auto& r) { return jampack::extended_xyz_text(r); }, false);
  return 0;
}
