#pragma once
/// \file
/// Soft repulsion with a general exponent.

#include <algorithm>
#include <cmath>

#include "concepts.hpp"

namespace jampack {

/// General soft-sphere repulsion (Durian 1995; O'Hern et al. 2003):
///   V(r) = (epsilon/alpha) (1 - r/D)^alpha for r < D, else 0,   alpha > 1.
/// alpha = 2 is `harmonic`, alpha = 5/2 is `hertzian`: those two fix the exponent at compile time
/// and avoid the pow() call, this one takes it at run time.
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
    const Scalar delta = Scalar(1) - r * inv_d;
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
static_assert(PairPotentialWithCurvature<power_law<double>>);
static_assert(PairPotentialWithCurvature<power_law<long double>>);
static_assert(BatchedPairPotential<power_law<double>> && BatchedPairPotential<power_law<long double>>);

}  // namespace jampack
