#pragma once
// The scalars the tests run with: double and long double, and quad where the build has it
// (JAMPACK_QUAD: the tests link jampack::quad, which defines JAMPACK_HAS_QUAD).
// jt::sqrt, jt::fabs, ... are the math functions for every test scalar: std's overloads and,
// for quad, Boost's (a std:: qualified call never finds those).

#include <jampack/core/scalar.hpp>

#include <cmath>
#include <cstdlib>
#include <type_traits>

#ifdef JAMPACK_HAS_QUAD
#include <jampack/core/quad.hpp>
#define JT_EVERY_SCALAR double, long double, jampack::quad
/// `, CASES(D, jampack::quad)` where the build has quad, else nothing: appended to a list of
/// test cases written for double and long double.
#define JT_AND_QUAD(CASES, D) , CASES(D, jampack::quad)
#else
#define JT_EVERY_SCALAR double, long double
#define JT_AND_QUAD(CASES, D)
#endif

// JT_SCALARS: the scalars of the physics tests. JAMPACK_TEST_DOUBLE_ONLY (the sanitizer build,
// tests/CMakeLists.txt) runs them in double only, the scalar of the SIMD kernel and of the
// programs' default: the release suite runs every scalar, and the sanitizers look for memory
// errors and undefined behaviour in index and buffer arithmetic that no scalar changes, in half
// the compile and run time. JT_EVERY_SCALAR keeps every scalar in both builds: the readers,
// writers and scalar functions, whose long double and quad paths are code of their own (strtold,
// string constructors, x87 layout).
// JT_IF_LONG_DOUBLE(cases...): `, cases...`, or nothing in the sanitizer build; appended to a
// list of test cases written out for double.
#ifdef JAMPACK_TEST_DOUBLE_ONLY
#define JT_SCALARS double
/// double and long double only (double in the sanitizer build): for the named tests where
/// quad's software arithmetic would take minutes (each says why); quad runs the rest.
#define JT_SCALARS_NOT_QUAD double
#define JT_IF_LONG_DOUBLE(...)
#else
#define JT_SCALARS JT_EVERY_SCALAR
#define JT_SCALARS_NOT_QUAD double, long double
#define JT_IF_LONG_DOUBLE(...) , __VA_ARGS__
#endif

namespace jt {
using std::abs, std::fabs, std::sqrt, std::cbrt, std::pow, std::hypot, std::floor, std::round, std::nearbyint,
    std::trunc, std::ldexp, std::nextafter, std::isnan, std::isinf, std::isfinite;
#ifdef JAMPACK_HAS_QUAD
using boost::multiprecision::abs, boost::multiprecision::fabs, boost::multiprecision::sqrt, boost::multiprecision::cbrt,
    boost::multiprecision::pow, boost::multiprecision::hypot, boost::multiprecision::floor, boost::multiprecision::round,
    boost::multiprecision::nearbyint, boost::multiprecision::trunc, boost::multiprecision::ldexp,
    boost::multiprecision::nextafter, boost::multiprecision::isnan, boost::multiprecision::isinf,
    boost::multiprecision::isfinite;
#endif

/// The S nearest to a decimal literal: strtod, strtold, or the class type's string constructor.
template <class S>
S decimal(const char* text) {
  if constexpr (std::is_same_v<S, double>) return std::strtod(text, nullptr);
  else if constexpr (std::is_same_v<S, long double>) return std::strtold(text, nullptr);
  else return S(text);
}
}  // namespace jt
