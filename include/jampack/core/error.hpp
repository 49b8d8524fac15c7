#pragma once
/// \file
/// Errors. Bad user input throws `invalid_input`; expected outcomes of a computation (no
/// convergence, no jamming bracket) are statuses in returned results, never exceptions.

#include <sstream>
#include <stdexcept>
#include <string>

namespace jampack {

/// Thrown for input that can never give a meaningful simulation: a diameter <= 0, N < 2, phi
/// outside (0, 1), a non-finite coordinate, a box smaller than twice the interaction range, a
/// malformed file. The message names the offending value.
class invalid_input : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

namespace detail {

/// Builds the message from streamable pieces, so that every check names its value:
/// `throw_invalid("diameter ", i, " is ", d, "; diameters must be > 0")`.
template <class... Parts>
[[noreturn]] void throw_invalid(const Parts&... parts) {
  std::ostringstream out;
  out.precision(17);
  (out << ... << parts);
  throw invalid_input(out.str());
}

}  // namespace detail
}  // namespace jampack
