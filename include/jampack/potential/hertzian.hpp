#pragma once
/// \file
/// Hertzian contact repulsion.

#include <algorithm>
#include <cmath>

#include "concepts.hpp"

namespace jampack {

/// Hertzian repulsion of elastic spheres (Johnson, Contact Mechanics; alpha = 5/2):
///   V(r) = (2 epsilon/5) (1 - r/D)^(5/2) for r < D, else 0.
/// Force on i: epsilon delta^(3/2) / D along r_ij; d2V/dr2 = (3/2) epsilon delta^(1/2) / D^2.
template <class Scalar = double>
struct hertzian {
  using scalar_type = Scalar;
  Scalar epsilon{1};

  static constexpr const char* name() noexcept { return "hertzian"; }
  static constexpr Scalar exponent() noexcept { return Scalar(2.5); }

  pair_eval<Scalar> evaluate(Scalar r, Scalar d) const noexcept {
    using std::sqrt;
    const Scalar inv_d = Scalar(1) / d;
    // clamped as in evaluate_rinv: within an ulp of contact a fused 1 - r (1/D) can be -1e-17,
    // whose root would be NaN
    const Scalar delta = std::max(Scalar(1) - r * inv_d, Scalar(0));
    const Scalar delta_3_2 = delta * sqrt(delta);
    return {Scalar(2) / Scalar(5) * epsilon * delta * delta_3_2, epsilon * delta_3_2 * inv_d / r};
  }
  /// The same from r^2, rinv = 1/r and inv_d = 1/D, for scalars and SIMD lanes alike (the
  /// exponent 5/2 fixed at compile time: one square root, no pow). delta is clamped at 0 before
  /// the root, so a pair that rounds to delta <= 0 gets exactly zero, and lanes beyond the
  /// cutoff (which the loop discards) stay finite.
  template <class V>
  pair_eval<V> evaluate_rinv(const V& r2, const V& rinv, const V& inv_d) const noexcept {
    using std::max;
    using std::sqrt;
    const V delta = max(V(Scalar(1)) - r2 * rinv * inv_d, V(Scalar(0)));
    const V delta_3_2 = delta * sqrt(delta);
    return {(Scalar(2) / Scalar(5) * epsilon) * (delta * delta_3_2), (epsilon * inv_d) * (delta_3_2 * rinv)};
  }
  Scalar energy(Scalar r, Scalar d) const noexcept {
    using std::sqrt;
    if (!(r < d)) return Scalar(0);
    const Scalar delta = Scalar(1) - r / d;
    return Scalar(2) / Scalar(5) * epsilon * delta * delta * sqrt(delta);
  }
  Scalar stiffness(Scalar r, Scalar d) const noexcept {
    using std::sqrt;
    if (!(r < d)) return Scalar(0);
    const Scalar delta = Scalar(1) - r / d;
    return Scalar(1.5) * epsilon * sqrt(delta) / (d * d);
  }
  constexpr Scalar cutoff(Scalar d) const noexcept { return d; }
};
static_assert(PairPotentialWithCurvature<hertzian<double>>);
static_assert(PairPotentialWithCurvature<hertzian<long double>>);
static_assert(BatchedPairPotential<hertzian<double>> && BatchedPairPotential<hertzian<long double>>);

}  // namespace jampack
