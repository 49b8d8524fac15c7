#pragma once
/// \file
/// Hertzian contact repulsion.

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
    const Scalar delta = Scalar(1) - r * inv_d;
    const Scalar delta_3_2 = delta * sqrt(delta);
    return {Scalar(2) / Scalar(5) * epsilon * delta * delta_3_2, epsilon * delta_3_2 * inv_d / r};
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

}  // namespace jampack
