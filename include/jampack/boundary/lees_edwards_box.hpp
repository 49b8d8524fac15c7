#pragma once
/// \file
/// Sheared periodic box (Lees-Edwards boundary conditions in their triclinic form).

#include <algorithm>
#include <cmath>

#include "../core/error.hpp"
#include "concepts.hpp"

namespace jampack {

/// Periodic box under simple shear: x is displaced by gamma times the gradient coordinate g
/// (z in 3D, y in 2D). The cell matrix is h = diag(L) + t e_x e_g^T with tilt t = gamma L_g
/// reduced into [-L_x/2, L_x/2): subtracting L_x from t maps the image lattice onto itself, so
/// physics is exactly periodic in the tilt while any accumulated strain (7.3, say) is kept in
/// `strain()`. With |t| <= L_x/2 the narrowest width of the cell never drops below
/// L_x / sqrt(1 + (L_x / 2 L_g)^2), which `min_width()` reports, so the scene's range check
/// holds at every strain. Minimum image is fractional rounding, gradient axis first: it returns
/// the nearest image of every separation shorter than min_width()/2.
template <int Dim, class Scalar = double>
class lees_edwards_box {
  static_assert(Dim == 2 || Dim == 3, "jampack simulates 2D and 3D systems only");

 public:
  static constexpr int dim = Dim;
  static constexpr int gradient_axis = Dim - 1;  // y in 2D, z in 3D; flow along x
  using scalar_type = Scalar;
  using vector_type = vector_t<Dim, Scalar>;
  using matrix_type = matrix_t<Dim, Scalar>;
  static constexpr const char* name() noexcept { return "lees-edwards"; }

  lees_edwards_box() : lees_edwards_box(vector_type::Ones()) {}
  explicit lees_edwards_box(const vector_type& lengths, Scalar strain = 0) : m_l(lengths) {
    using std::isfinite;
    for (int k = 0; k < Dim; ++k)
      if (!(m_l[k] > 0) || !isfinite(m_l[k]))
        detail::throw_invalid("box length along axis ", k, " is ", m_l[k], "; it must be finite and > 0");
    m_inv = m_l.cwiseInverse();
    set_strain(strain);
  }
  static lees_edwards_box cube(Scalar volume, Scalar strain = 0) {
    using std::pow;
    if (!(volume > 0)) detail::throw_invalid("box volume is ", volume, "; it must be > 0");
    return lees_edwards_box(vector_type::Constant(pow(volume, Scalar(1) / Dim)), strain);
  }

  const vector_type& lengths() const noexcept { return m_l; }
  Scalar volume() const noexcept { return m_l.prod(); }
  /// Accumulated shear strain gamma (never reduced).
  Scalar strain() const noexcept { return m_strain; }
  /// Tilt of the cell, gamma L_g reduced into [-L_x/2, L_x/2).
  Scalar tilt() const noexcept { return m_tilt; }

  /// Smallest width of the cell over all tilts |t| <= L_x/2 (see the class comment).
  Scalar min_width() const noexcept {
    using std::sqrt;
    const Scalar q = m_l[0] / (2 * m_l[gradient_axis]);
    return std::min(m_l.minCoeff(), m_l[0] / sqrt(1 + q * q));
  }

  /// h with the unreduced tilt gamma L_g: the affine map from fractional coordinates that the
  /// particles actually followed (neighbor lists track deformations with it).
  matrix_type affine_matrix() const {
    matrix_type h = m_l.asDiagonal();
    h(0, gradient_axis) = m_strain * m_l[gradient_axis];
    return h;
  }

  vector_type minimum_image(vector_type d) const noexcept {
    const Scalar n = detail::round_nearest(d[gradient_axis] * m_inv[gradient_axis]);
    d[gradient_axis] -= n * m_l[gradient_axis];
    d[0] -= n * m_tilt;
    for (int k = 0; k < gradient_axis; ++k) d[k] -= m_l[k] * detail::round_nearest(d[k] * m_inv[k]);
    return d;
  }
  /// Fractional coordinates in the reduced cell (not wrapped).
  vector_type fractional(const vector_type& x) const noexcept {
    vector_type s = x.cwiseProduct(m_inv);
    s[0] -= m_tilt * m_inv[0] * s[gradient_axis];
    return s;
  }
  vector_type cartesian(const vector_type& s) const noexcept {
    vector_type x = s.cwiseProduct(m_l);
    x[0] += m_tilt * s[gradient_axis];
    return x;
  }

  /// gamma -> gamma + dgamma. Only the cell changes; protocols move the particles affinely.
  void shear_by(Scalar dgamma) { set_strain(m_strain + dgamma); }
  void set_strain(Scalar gamma) {
    using std::isfinite;
    if (!isfinite(gamma)) detail::throw_invalid("shear strain is ", gamma, "; it must be finite");
    m_strain = gamma;
    const Scalar t = gamma * m_l[gradient_axis];
    Scalar r = t - m_l[0] * detail::floor_fast(t * m_inv[0] + Scalar(0.5));
    // the floor of a rounded quotient can be off by one at the interval ends: fix it exactly
    const Scalar half = Scalar(0.5) * m_l[0];
    if (r < -half) r += m_l[0];
    if (r >= half) r -= m_l[0];
    m_tilt = r;
  }
  /// Isotropic rescaling L -> f L at fixed strain (the caller scales the positions with it).
  void scale_by(Scalar f) {
    if (!(f > 0)) detail::throw_invalid("box scale factor is ", f, "; it must be > 0");
    m_l *= f;
    m_inv = m_l.cwiseInverse();
    set_strain(m_strain);
  }

 private:
  vector_type m_l;
  vector_type m_inv;
  Scalar m_strain{0};
  Scalar m_tilt{0};
};
static_assert(ShearableBoundary<lees_edwards_box<2>>);
static_assert(ShearableBoundary<lees_edwards_box<3, long double>>);
static_assert(VolumeControlledBoundary<lees_edwards_box<3>>);

}  // namespace jampack
