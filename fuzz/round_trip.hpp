#pragma once
// What every fuzz target checks of an input that a reader accepts: the record passes
// check_record, the writer of the same format writes it, the reader reads that text back to the
// same bits, and the record builds jampack's box and sizes. Anything else than invalid_input
// thrown anywhere, a difference after the round trip, or a sanitizer report is a crash.

#include <jampack/io.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <istream>
#include <limits>
#include <streambuf>
#include <sstream>
#include <string>
#include <type_traits>

namespace jampack_fuzz {

[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "jampack fuzz: %s\n", what);
  std::abort();
}

/// Bytes that carry the value (x87 long double: 10 of its 16).
template <class S>
bool same_bits(const S& a, const S& b) {
  constexpr std::size_t n = std::is_same_v<S, long double> && std::numeric_limits<long double>::digits == 64 ? 10 : sizeof(S);
  return std::memcmp(&a, &b, n) == 0;
}

template <class S>
bool same_bits(const std::vector<S>& a, const std::vector<S>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_bits(a[i], b[i])) return false;
  return true;
}

template <class S>
void check_same(const jampack::configuration_record<S>& a, const jampack::configuration_record<S>& b) {
  if (a.dim != b.dim) fail("round trip changed dim");
  for (std::size_t k = 0; k < 3; ++k)
    if (!same_bits(a.lengths[k], b.lengths[k])) fail("round trip changed a box length");
  if (!same_bits(a.tilt, b.tilt)) fail("round trip changed the tilt");
  if (!same_bits(a.strain, b.strain)) fail("round trip changed the strain");
  if (!same_bits(a.coords, b.coords)) fail("round trip changed a coordinate");
  if (!same_bits(a.diameters, b.diameters)) fail("round trip changed a diameter");
  if (a.types != b.types) fail("round trip changed a type");
  if (a.sizes_label != b.sizes_label) fail("round trip changed the sizes label");
}

/// A stream over a buffer that cannot seek, like a pipe: the readers then do not know how many
/// bytes are left and must still accept and refuse exactly what they do for a seekable stream.
class unseekable_buffer : public std::streambuf {
 public:
  explicit unseekable_buffer(const std::string& s) {
    char* p = const_cast<char*>(s.data());
    setg(p, p, p + s.size());
  }
};

/// Parse with `parse`; if accepted, write with `text_of`, parse again and compare; then build
/// the policies a program builds from a record.
template <class S, class Parse, class TextOf>
void check_input(const std::string& input, Parse parse, TextOf text_of, bool also_unseekable) {
  bool unseekable_accepts = true;
  if (also_unseekable) try {
    unseekable_buffer buf(input);
    std::istream in(&buf);
    (void)parse(in);
  } catch (const jampack::invalid_input&) {
    unseekable_accepts = false;
  }
  jampack::configuration_record<S> r;
  try {
    std::istringstream in(input);
    r = parse(in);
  } catch (const jampack::invalid_input&) {
    if (also_unseekable && unseekable_accepts) fail("a seekable stream is refused where an unseekable one is accepted");
    return;  // refused with a message: what a reader should do with bad input
  }
  if (also_unseekable && !unseekable_accepts) fail("an unseekable stream is refused where a seekable one is accepted");
  try {
    jampack::check_record(r);
  } catch (const jampack::invalid_input& e) {
    std::fprintf(stderr, "%s\n", e.what());
    fail("a record the reader accepted fails check_record");
  }
  std::string text;
  try {
    text = text_of(r);
  } catch (const jampack::invalid_input& e) {
    std::fprintf(stderr, "%s\n", e.what());
    fail("the writer refused a record the reader accepted");
  }
  try {
    std::istringstream in(text);
    check_same(r, parse(in));
  } catch (const jampack::invalid_input& e) {
    std::fprintf(stderr, "%s\n", e.what());
    fail("the reader refused what the writer wrote");
  }
  try {
    (void)jampack::sizes_of(r);
    (void)jampack::two_class_sizes_of(r);
    if (r.dim == 2) {
      (void)jampack::box_of<2, S>(r);
      (void)jampack::positions_of<2, S>(r);
    } else {
      (void)jampack::box_of<3, S>(r);
      (void)jampack::positions_of<3, S>(r);
    }
  } catch (const jampack::invalid_input&) {
    // a policy may refuse a record (none does today); it must say so with invalid_input
  }
}

}  // namespace jampack_fuzz
