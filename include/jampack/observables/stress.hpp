#pragma once
/// \file
/// Stress, pressure, shear stress and macroscopic friction from an evaluation's virial.
///
/// Sign convention (the paper's Methods): sigma = -(1/V) sum_{i<j} f_ij (outer) r_ij, with
/// r_ij = r_i - r_j and f_ij the force on i from j, and P = (1/(d V)) sum_{i<j} f_ij . r_ij.
/// For repulsive contacts P > 0, the diagonal of sigma is negative, and the shear component
/// sigma_xg (g the gradient axis: z in 3D, y in 2D) equals (1/V) dU/dgamma: positive when shear
/// loads the packing. These identities are pinned by finite-difference tests.

#include "../core/vector.hpp"
#include "../scene.hpp"

namespace jampack {

template <int Dim, class S>
matrix_t<Dim, S> stress_tensor(const evaluation<Dim, S>& e, S volume) {
  return -e.virial / volume;
}

template <int Dim, class S>
S pressure(const evaluation<Dim, S>& e, S volume) {
  return e.virial.trace() / (S(Dim) * volume);
}

/// sigma_xz in 3D, sigma_xy in 2D: the component conjugate to the simple-shear strain.
template <int Dim, class S>
S shear_stress(const evaluation<Dim, S>& e, S volume) {
  return -e.virial(0, Dim - 1) / volume;
}

/// Macroscopic friction mu = sigma_xg / P (0 when P = 0: an unjammed packing carries no load).
template <int Dim, class S>
S macroscopic_friction(const evaluation<Dim, S>& e, S volume) {
  const S p = pressure(e, volume);
  return p != S(0) ? shear_stress(e, volume) / p : S(0);
}

}  // namespace jampack
