#pragma once
/// \file
/// Orthorhombic periodic box.

#include <cmath>

#include "../core/error.hpp"
#include "concepts.hpp"

namespace jampack {

/// Periodic box with edge lengths L_k, origin at 0. Minimum image by rounding each component;
/// it is the true nearest image for every separation shorter than min(L)/2, which the scene
/// enforces (interaction range plus skin below half the smallest width).
template <int Dim, class Scalar = double>
class periodic_box {
  static_assert(Dim == 2 || Dim == 3, "jampack simulates 2D and 3D systems only");

 public:
  static constexpr int dim = Dim;
  using scalar_type = Scalar;
  using vector_type = vector_t<Dim, Scalar>;
  using matrix_type = matrix_t<Dim, Scalar>;
  static constexpr const char* name() noexcept { return "periodic"; }

  periodic_box() : periodic_box(vector_type::Ones()) {}
  explicit periodic_box(const vector_type& lengths) : m_l(lengths) {
    using std::isfinite;
    for (int k = 0; k < Dim; ++k)
      if (!(m_l[k] > 0) || !isfinite(m_l[k]))
        detail::throw_invalid("box length along axis ", k, " is ", m_l[k], "; it must be finite and > 0");
    update_inverse();
  }
  /// Cube (square in 2D) of the given volume (area).
  static periodic_box cube(Scalar volume) {
    using std::pow;
    if (!(volume > 0)) detail::throw_invalid("box volume is ", volume, "; it must be > 0");
    return periodic_box(vector_type::Constant(pow(volume, Scalar(1) / Dim)));
  }

  const vector_type& lengths() const noexcept { return m_l; }
  Scalar volume() const noexcept { return m_l.prod(); }
  Scalar min_width() const noexcept { return m_l.minCoeff(); }
  matrix_type affine_matrix() const { return m_l.asDiagonal(); }

  vector_type minimum_image(vector_type d) const noexcept {
    for (int k = 0; k < Dim; ++k) d[k] -= m_l[k] * detail::round_nearest(d[k] * m_inv[k]);
    return d;
  }
  /// Fractional coordinates s = h^-1 x (not wrapped).
  vector_type fractional(const vector_type& x) const noexcept { return x.cwiseProduct(m_inv); }
  vector_type cartesian(const vector_type& s) const noexcept { return s.cwiseProduct(m_l); }

  /// Isotropic rescaling L -> f L (the caller scales the positions with it).
  void scale_by(Scalar f) {
    if (!(f > 0)) detail::throw_invalid("box scale factor is ", f, "; it must be > 0");
    m_l *= f;
    update_inverse();
  }

 private:
  void update_inverse() { m_inv = m_l.cwiseInverse(); }
  vector_type m_l;
  vector_type m_inv;
};
static_assert(VolumeControlledBoundary<periodic_box<2>>);
static_assert(VolumeControlledBoundary<periodic_box<3, long double>>);
static_assert(!ShearableBoundary<periodic_box<3>>);

}  // namespace jampack
