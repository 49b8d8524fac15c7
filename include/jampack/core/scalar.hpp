#pragma once
/// \file
/// The scalar axis: `double` (fast default) and `long double` (x87 80-bit on x86-64, 64-bit
/// mantissa); a class type opts in through is_real_scalar. Every position, box length
/// and reduction of a scene uses its scalar; there is no hidden double anywhere in the physics.

#include <cmath>
#include <concepts>
#include <limits>
#include <numbers>
#include <type_traits>

namespace jampack {

/// Opt-in trait for floating types that are not `std::floating_point` (a class-type quad, say).
template <class T>
struct is_real_scalar : std::bool_constant<std::floating_point<T>> {};

/// A real scalar usable in a scene: IEEE-like, with numeric_limits and the usual math functions
/// reachable by unqualified call (ADL or `using std::sqrt`).
template <class T>
concept RealScalar = is_real_scalar<T>::value && std::numeric_limits<T>::is_specialized &&
                     requires(T a) {
                       { a + a } -> std::convertible_to<T>;
                       { a * a } -> std::convertible_to<T>;
                     };

static_assert(RealScalar<double>);
static_assert(RealScalar<long double>);
static_assert(!RealScalar<int>);

/// Human-readable scalar name for summaries and benchmark labels.
template <class T>
constexpr const char* scalar_name() {
  if constexpr (std::is_same_v<T, double>) return "double";
  else if constexpr (std::is_same_v<T, long double>) return "long-double";
  else if constexpr (std::is_same_v<T, float>) return "float";
  else return "other";
}

/// pi in S: std::numbers for the standard floating types, which it is defined for only; acos(-1)
/// by unqualified call for a class type (libquadmath's acosq(-1) is pi correctly rounded).
template <class S>
constexpr S pi() {
  if constexpr (std::is_floating_point_v<S>) {
    return std::numbers::pi_v<S>;
  } else {
    using std::acos;
    return acos(S(-1));
  }
}

namespace detail {

/// Nearest integer (ties away from zero) as a scalar. A cast instead of std::nearbyint: without
/// SSE4.1 nearbyint is a library call, and this is on the minimum-image hot path. For the
/// standard floating types the half is given the sign of s by copysign, not by `s >= 0 ? ..`,
/// which compilers may turn into a branch on the sign of a separation (a coin toss per pair);
/// the two agree for every finite s, -0 included.
/// Beyond 2^62 in magnitude (and for NaN) s is returned as it is: the cast to long long would be
/// undefined there, and every double that large is an integer already.
template <class S>
inline S round_nearest(S s) noexcept {
  const S big = S(4611686018427387904.0L);  // 2^62
  const bool small = s < big && s > -big;   // false for NaN
  const S c = small ? s : S(0);
  S r;
  if constexpr (std::is_floating_point_v<S>) {
    r = static_cast<S>(static_cast<long long>(c + std::copysign(S(0.5), c)));
  } else {
    r = static_cast<S>(static_cast<long long>(c + (c >= S(0) ? S(0.5) : S(-0.5))));
  }
  return small ? r : s;
}

/// floor as a scalar, by the same cast (arguments here are fractional coordinates of moderate size).
template <class S>
inline S floor_fast(S s) noexcept {
  const auto n = static_cast<long long>(s);
  return static_cast<S>(s < static_cast<S>(n) ? n - 1 : n);
}

}  // namespace detail
}  // namespace jampack
