#pragma once
/// \file
/// Affine deformations of a configuration together with its box: simple shear and isotropic
/// rescaling. The positions follow the same linear map as the image lattice, so every
/// minimum-image separation deforms affinely too.

#include <cmath>

#include "concepts.hpp"

namespace jampack {

/// Simple shear by dgamma: x -> x + dgamma * g (g = z in 3D, y in 2D), and the box tilt with it.
template <ShearableBoundary Box, class X>
void affine_shear(Box& box, X& x, typename Box::scalar_type dgamma) {
  x.row(0) += dgamma * x.row(Box::dim - 1);
  box.shear_by(dgamma);
}

/// Isotropic rescaling of lengths by f (volume by f^d): x -> f x, L -> f L.
template <VolumeControlledBoundary Box, class X>
void affine_scale(Box& box, X& x, typename Box::scalar_type f) {
  box.scale_by(f);
  x *= f;
}

/// Rescale lengths so that the packing fraction goes from phi_now to phi_target (f^d = phi_now / phi_target).
template <VolumeControlledBoundary Box, class X>
void affine_set_packing_fraction(Box& box, X& x, typename Box::scalar_type phi_now,
                                 typename Box::scalar_type phi_target) {
  using std::pow;
  using S = typename Box::scalar_type;
  affine_scale(box, x, pow(phi_now / phi_target, S(1) / S(Box::dim)));
}

/// Wrap every particle into the primary cell (fractional coordinates in [0, 1)). Physics is
/// unchanged; files written after this open cleanly in LAMMPS and OVITO.
template <Boundary Box, class X>
void wrap_into_box(const Box& box, X& x) {
  using S = typename Box::scalar_type;
  using std::floor;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    vector_t<Box::dim, S> s = box.fractional(x.col(i).eval());
    for (int k = 0; k < Box::dim; ++k) {
      s[k] -= floor(s[k]);
      if (s[k] >= S(1)) s[k] = S(0);  // -tiny + 1 rounds to 1
    }
    x.col(i) = box.cartesian(s);
  }
}

}  // namespace jampack
