#pragma once
/// \file
/// Harmonic contact repulsion.

#include "concepts.hpp"

namespace jampack {

/// Harmonic repulsion (O'Hern et al., PRE 68, 011306, 2003; the paper's v_ij):
///   V(r) = (epsilon/2) (1 - r/D)^2 for r < D, else 0.
/// Units: energy epsilon, length the contact distance D. Force on i: epsilon delta / D along
/// r_ij, delta = 1 - r/D. Pair stiffness d2V/dr2 = epsilon / D^2 inside contact.
template <class Scalar = double>
struct harmonic {
  using scalar_type = Scalar;
  Scalar epsilon{1};

  static constexpr const char* name() noexcept { return "harmonic"; }
  static constexpr Scalar exponent() noexcept { return Scalar(2); }

  constexpr pair_eval<Scalar> evaluate(Scalar r, Scalar d) const noexcept {
    const Scalar inv_d = Scalar(1) / d;
    const Scalar delta = Scalar(1) - r * inv_d;  // dimensionless overlap
    return {Scalar(0.5) * epsilon * delta * delta, epsilon * delta * inv_d / r};
  }
  /// The same from r^2, rinv = 1/r and inv_d = 1/D, for scalars and SIMD lanes alike:
  /// delta = 1 - r^2 rinv / D and -(1/r) dV/dr = epsilon delta / (D r).
  template <class V>
  constexpr pair_eval<V> evaluate_rinv(const V& r2, const V& rinv, const V& inv_d) const noexcept {
    const V delta = V(Scalar(1)) - r2 * rinv * inv_d;
    return {(Scalar(0.5) * epsilon) * (delta * delta), (epsilon * inv_d) * (delta * rinv)};
  }
  constexpr Scalar energy(Scalar r, Scalar d) const noexcept {
    if (!(r < d)) return Scalar(0);
    const Scalar delta = Scalar(1) - r / d;
    return Scalar(0.5) * epsilon * delta * delta;
  }
  constexpr Scalar stiffness(Scalar r, Scalar d) const noexcept { return r < d ? epsilon / (d * d) : Scalar(0); }
  constexpr Scalar cutoff(Scalar d) const noexcept { return d; }
};
static_assert(PairPotentialWithCurvature<harmonic<double>>);
static_assert(PairPotentialWithCurvature<harmonic<long double>>);
static_assert(BatchedPairPotential<harmonic<double>> && BatchedPairPotential<harmonic<long double>>);

}  // namespace jampack
