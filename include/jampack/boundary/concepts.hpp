#pragma once
/// \file
/// Boundary concepts. A boundary knows the periodic lattice: the minimum image of a separation,
/// the volume, and fractional coordinates (for cell lists). Capabilities are refinements:
/// `ShearableBoundary` adds an accumulated simple-shear strain, `VolumeControlledBoundary` an
/// isotropic rescaling. The flow direction is always x (axis 0) and the gradient direction the
/// last axis (y in 2D, z in 3D): one code path for both dimensions.

#include <concepts>

#include "../core/scalar.hpp"
#include "../core/vector.hpp"

namespace jampack {

template <class B>
concept Boundary = RealScalar<typename B::scalar_type> && (B::dim == 2 || B::dim == 3) &&
    requires(const B& b, const vector_t<B::dim, typename B::scalar_type>& v) {
      { b.minimum_image(v) } -> std::same_as<vector_t<B::dim, typename B::scalar_type>>;
      { b.fractional(v) } -> std::same_as<vector_t<B::dim, typename B::scalar_type>>;
      { b.cartesian(v) } -> std::same_as<vector_t<B::dim, typename B::scalar_type>>;
      { b.volume() } -> std::same_as<typename B::scalar_type>;
      { b.min_width() } -> std::same_as<typename B::scalar_type>;
      { b.lengths() } -> std::same_as<const vector_t<B::dim, typename B::scalar_type>&>;
      { b.affine_matrix() } -> std::same_as<matrix_t<B::dim, typename B::scalar_type>>;
      { B::name() } -> std::convertible_to<const char*>;
    };

/// A boundary whose volume can change by an isotropic factor (compression, enthalpy).
template <class B>
concept VolumeControlledBoundary = Boundary<B> && requires(B& b, typename B::scalar_type f) {
  b.scale_by(f);
};

/// A Lees-Edwards (sheared periodic) boundary: x is sheared by the gradient coordinate.
template <class B>
concept ShearableBoundary = Boundary<B> && requires(B& b, const B& cb, typename B::scalar_type g) {
  b.shear_by(g);
  b.set_strain(g);
  { cb.strain() } -> std::same_as<typename B::scalar_type>;
  { cb.tilt() } -> std::same_as<typename B::scalar_type>;
};

}  // namespace jampack
