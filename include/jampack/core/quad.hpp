#pragma once
/// \file
/// Quad precision as a scene scalar: `jampack::quad`, Boost.Multiprecision's `float128` (IEEE
/// binary128, 113-bit mantissa, machine epsilon 1.9e-34) over GCC's libquadmath. Its arithmetic
/// is in software, far slower than double; it is for pushing residuals below what long double
/// reaches (docs/stability.md), not for production runs.
///
/// This header is optional and the only one that needs Boost and libquadmath: with CMake, link
/// `jampack::quad` (defined where libquadmath links: it adds `-lquadmath` and defines
/// JAMPACK_HAS_QUAD); `jampack::jampack` alone never includes it. Boost's float128 needs GNU
/// extensions (`-std=gnu++20`, CMake's default CXX_EXTENSIONS ON), without which libstdc++ does
/// not treat `__float128` as arithmetic. Expression templates are off in `float128`, so `a * b
/// + c` is a `float128`, as the generic code expects.

#if defined(__STRICT_ANSI__)
#error "jampack/core/quad.hpp needs GNU extensions: compile with -std=gnu++20 (CMake: CXX_EXTENSIONS ON, the default)"
#endif

#include <boost/multiprecision/float128.hpp>

#include "scalar.hpp"

namespace jampack {

/// IEEE binary128 (Boost float128, libquadmath).
using quad = boost::multiprecision::float128;

template <>
struct is_real_scalar<quad> : std::true_type {};

static_assert(RealScalar<quad>);
static_assert(std::numeric_limits<quad>::digits == 113);
static_assert(std::numeric_limits<quad>::max_digits10 == 36);

template <>
constexpr const char* scalar_name<quad>() {
  return "quad";
}

}  // namespace jampack
