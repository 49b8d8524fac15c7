#pragma once
/// \file
/// Soft repulsion with a general exponent: at run time (`power_law`) or a half-integer fixed at
/// compile time (`half_integer_power_law`).

#include <algorithm>
#include <cmath>

#include "concepts.hpp"

namespace jampack {

/// General soft-sphere repulsion (Durian 1995; O'Hern et al. 2003):
///   V(r) = (epsilon/alpha) (1 - r/D)^alpha for r < D, else 0,   alpha > 1.
/// alpha = 2 is `harmonic`, alpha = 5/2 is `hertzian`: those two fix the exponent at compile time
/// and avoid the pow() call, as `half_integer_power_law` does for any half-integer alpha; this
/// one takes it at run time.
/// Force on i: epsilon delta^(alpha-1) / D along r_ij; d2V/dr2 = (alpha-1) epsilon delta^(alpha-2) / D^2.
template <class Scalar = double>
struct power_law {
  using scalar_type = Scalar;
  Scalar epsilon{1};
  Scalar alpha{2};

  static constexpr const char* name() noexcept { return "power-law"; }
  constexpr Scalar exponent() const noexcept { return alpha; }

  pair_eval<Scalar> evaluate(Scalar r, Scalar d) const noexcept {
    using std::pow;
    const Scalar inv_d = Scalar(1) / d;
    const Scalar delta = std::max(Scalar(1) - r * inv_d, Scalar(0));  // as evaluate_rinv: no pow of -1e-17
    const Scalar delta_am1 = pow(delta, alpha - Scalar(1));
    return {epsilon * delta_am1 * delta / alpha, epsilon * delta_am1 * inv_d / r};
  }
  /// The same from r^2, rinv = 1/r and inv_d = 1/D, for scalars and SIMD lanes alike: the
  /// exponent is known at run time only, so one pow per pair (std::pow for scalars, the lanes'
  /// own for SIMD: core/simd_math.hpp). delta is clamped at 0, so a pair that rounds to
  /// delta <= 0 gets exactly zero and lanes beyond the cutoff stay finite.
  template <class V>
  pair_eval<V> evaluate_rinv(const V& r2, const V& rinv, const V& inv_d) const noexcept {
    using std::max;
    using std::pow;
    const V delta = max(V(Scalar(1)) - r2 * rinv * inv_d, V(Scalar(0)));
    const V delta_am1 = pow(delta, V(alpha - Scalar(1)));
    return {(epsilon / alpha) * (delta_am1 * delta), (epsilon * inv_d) * (delta_am1 * rinv)};
  }
  Scalar energy(Scalar r, Scalar d) const noexcept {
    using std::pow;
    if (!(r < d)) return Scalar(0);
    return epsilon / alpha * pow(Scalar(1) - r / d, alpha);
  }
  Scalar stiffness(Scalar r, Scalar d) const noexcept {
    using std::pow;
    if (!(r < d)) return Scalar(0);
    return (alpha - Scalar(1)) * epsilon * pow(Scalar(1) - r / d, alpha - Scalar(2)) / (d * d);
  }
  constexpr Scalar cutoff(Scalar d) const noexcept { return d; }
};
/// x^(TwiceExponent / 2) for x >= 0 by products and at most one square root (the power of a
/// half-integer exponent known at compile time), for scalars and SIMD lanes alike.
template <int TwiceExponent, class V>
V half_integer_power(const V& x) noexcept {
  static_assert(TwiceExponent >= 0);
  using std::sqrt;
  V p = V(1);
  if constexpr (TwiceExponent % 2 != 0) p = sqrt(x);
  for (int k = 0; k < TwiceExponent / 2; ++k) p = p * x;
  return p;
}

/// The power law with its exponent fixed at compile time, alpha = TwiceAlpha / 2 (a half-integer
/// >= 2: 2, 5/2, 3, 7/2, ...): V(r) = (epsilon/alpha) (1 - r/D)^alpha for r < D, as `power_law`
/// gives it, but delta^(alpha - 1) by products and at most one square root instead of pow (about
/// 1.1x harmonic in the packed kernel instead of 1.6x; docs/performance.md). TwiceAlpha = 4 and 5
/// are harmonic's and Hertz's laws (those keep their own types and arithmetic).
template <class Scalar = double, int TwiceAlpha = 7>
struct half_integer_power_law {
  static_assert(TwiceAlpha >= 4, "alpha = TwiceAlpha / 2 must be at least 2 (a finite stiffness at contact)");
  using scalar_type = Scalar;
  Scalar epsilon{1};

  static constexpr const char* name() noexcept { return "power-law"; }
  static constexpr Scalar exponent() noexcept { return Scalar(TwiceAlpha) / Scalar(2); }

  pair_eval<Scalar> evaluate(Scalar r, Scalar d) const noexcept {
    const Scalar inv_d = Scalar(1) / d;
    return from_overlap(Scalar(1) - r * inv_d, Scalar(1) / r, inv_d);
  }
  /// From r^2, rinv = 1/r and inv_d = 1/D, for scalars and SIMD lanes alike.
  template <class V>
  pair_eval<V> evaluate_rinv(const V& r2, const V& rinv, const V& inv_d) const noexcept {
    return from_overlap(V(Scalar(1)) - r2 * rinv * inv_d, rinv, inv_d);
  }
  Scalar energy(Scalar r, Scalar d) const noexcept {
    if (!(r < d)) return Scalar(0);
    return epsilon / exponent() * half_integer_power<TwiceAlpha>(Scalar(1) - r / d);
  }
  Scalar stiffness(Scalar r, Scalar d) const noexcept {
    if (!(r < d)) return Scalar(0);
    return (exponent() - Scalar(1)) * epsilon * half_integer_power<TwiceAlpha - 4>(Scalar(1) - r / d) / (d * d);
  }
  constexpr Scalar cutoff(Scalar d) const noexcept { return d; }

 private:
  // delta clamped at 0: a pair that rounds to delta <= 0 gets exactly zero, and lanes beyond the
  // cutoff (which the loop discards) stay finite
  template <class V>
  pair_eval<V> from_overlap(const V& delta_raw, const V& rinv, const V& inv_d) const noexcept {
    using std::max;
    const V delta = max(delta_raw, V(Scalar(0)));
    const V delta_am1 = half_integer_power<TwiceAlpha - 2>(delta);
    return {(epsilon / exponent()) * (delta_am1 * delta), (epsilon * inv_d) * (delta_am1 * rinv)};
  }
};

static_assert(PairPotentialWithCurvature<power_law<double>>);
static_assert(PairPotentialWithCurvature<power_law<long double>>);
static_assert(BatchedPairPotential<power_law<double>> && BatchedPairPotential<power_law<long double>>);
static_assert(PairPotentialWithCurvature<half_integer_power_law<double>> &&
              BatchedPairPotential<half_integer_power_law<long double, 6>>);

}  // namespace jampack
