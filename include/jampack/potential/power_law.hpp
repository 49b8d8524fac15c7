#pragma once
/// \file
/// Soft repulsion with a general exponent.

#include <cmath>

#include "concepts.hpp"

namespace jampack {

/// General soft-sphere repulsion (Durian 1995; O'Hern et al. 2003):
///   V(r) = (epsilon/alpha) (1 - r/D)^alpha for r < D, else 0,   alpha > 1.
/// alpha = 2 is `harmonic`, alpha = 5/2 is `hertzian`; those two avoid the pow() call.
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

}  // namespace jampack
