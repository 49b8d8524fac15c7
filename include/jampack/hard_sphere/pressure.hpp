#pragma once
/// \file
/// Reduced pressure Z = beta P / rho of hard spheres: equations of state, the contact-value
/// estimator for Monte Carlo, and block averages for the error bars.
///
/// Contact route (any dimension d, any diameters): for hard cores the virial theorem gives
///   Z = 1 + (1 / (d N)) lim_{eps -> 0} <n(eps)> / eps,
/// with n(eps) the number of pairs with 1 <= r_ij / D_ij < 1 + eps: the density of pairs in the
/// reduced gap x = r_ij / D_ij - 1 at contact. A histogram of x on [0, eps_max) is fitted by a
/// quadratic in x and extrapolated to x = 0; the fit is linear in the counts, so every
/// configuration gives its own unbiased-in-the-mean sample of Z, and samples average.
/// (Eppenga and Frenkel's virtual compression measures the same limit: a compression of the
/// lengths by a factor 1 - eps creates an overlap exactly where some x < eps.)

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "../core/error.hpp"
#include "system.hpp"

namespace jampack {

/// Moments M_k = <D^k> of a list of diameters.
template <class S>
double diameter_moment(const std::vector<S>& d, int k) {
  double m = 0;
  for (S x : d) m += std::pow(double(x), k);
  return m / double(d.size());
}

/// Boublik-Mansoori-Carnahan-Starling-Leland equation of state of a 3D hard-sphere mixture
/// (Boublik 1970; Mansoori, Carnahan, Starling, Leland, J. Chem. Phys. 54, 1523 (1971)), with
/// xi_k = (pi / 6) rho M_k and phi = xi_3:
///   Z = 1/(1 - phi) + 3 xi_1 xi_2 / (xi_0 (1 - phi)^2) + (3 - phi) xi_2^3 / (xi_0 (1 - phi)^3)
///     = 1/(1 - phi) + 3 phi (M1 M2 / M3) / (1 - phi)^2 + (3 - phi) phi^2 (M2^3 / M3^2) / (1 - phi)^3.
/// For equal spheres it is Carnahan-Starling, (1 + phi + phi^2 - phi^3) / (1 - phi)^3.
template <class S>
double bmcsl_reduced_pressure(const std::vector<S>& diameters, double phi) {
  if (!(phi > 0 && phi < 1)) detail::throw_invalid("packing fraction is ", phi, "; it must lie in (0, 1)");
  if (diameters.empty()) detail::throw_invalid("BMCSL needs at least one diameter");
  const double m1 = diameter_moment(diameters, 1), m2 = diameter_moment(diameters, 2), m3 = diameter_moment(diameters, 3);
  const double y = 1 - phi;
  return 1 / y + 3 * phi * (m1 * m2 / m3) / (y * y) + (3 - phi) * phi * phi * (m2 * m2 * m2 / (m3 * m3)) / (y * y * y);
}

/// Hard-disk mixtures (2D): Henderson's equation for equal disks, Z_H = (1 + phi^2/8)/(1 - phi)^2
/// (Henderson 1975), extended to mixtures by Santos, Yuste and Lopez de Haro (Mol. Phys. 96, 1
/// (1999)): Z = 1/(1 - phi) + (Z_H(phi) - 1/(1 - phi)) M1^2 / M2. Good to about 1% up to
/// phi ~ 0.65 for equal disks.
template <class S>
double disk_reduced_pressure(const std::vector<S>& diameters, double phi) {
  if (!(phi > 0 && phi < 1)) detail::throw_invalid("packing fraction is ", phi, "; it must lie in (0, 1)");
  const double m1 = diameter_moment(diameters, 1), m2 = diameter_moment(diameters, 2);
  const double y = 1 - phi;
  const double zh = (1 + phi * phi / 8) / (y * y);
  return 1 / y + (zh - 1 / y) * m1 * m1 / m2;
}

/// Mean and standard error of a series of (roughly independent) block values.
struct block_estimate {
  double mean = 0;
  double error = 0;  ///< standard error of the mean
  long blocks = 0;
};

inline block_estimate block_average(const std::vector<double>& v) {
  block_estimate e;
  e.blocks = static_cast<long>(v.size());
  if (v.empty()) return e;
  for (double x : v) e.mean += x;
  e.mean /= double(v.size());
  if (v.size() < 2) return e;
  double s2 = 0;
  for (double x : v) s2 += (x - e.mean) * (x - e.mean);
  e.error = std::sqrt(s2 / double(v.size() - 1) / double(v.size()));
  return e;
}

/// Z from the contact density of one configuration (see the file comment): pairs with reduced
/// gap x in [0, eps_max) binned into `bins`, a least-squares quadratic n(x) / (N dx) fitted to
/// the bins and extrapolated to x = 0.
class contact_pressure {
 public:
  explicit contact_pressure(double eps_max = 0.04, int bins = 10) : m_eps(eps_max), m_bins(bins) {
    if (!(eps_max > 0 && eps_max < 0.5)) detail::throw_invalid("contact window eps_max is ", eps_max, "; it must lie in (0, 0.5)");
    if (bins < 4) detail::throw_invalid("contact histogram has ", bins, " bins; it needs >= 4 for a quadratic fit");
    // weights of the intercept of the least-squares quadratic through the bin centres
    Eigen::MatrixXd a(bins, 3);
    const double h = eps_max / bins;
    for (int b = 0; b < bins; ++b) {
      const double x = (b + 0.5) * h;
      a(b, 0) = 1;
      a(b, 1) = x;
      a(b, 2) = x * x;
    }
    const Eigen::MatrixXd pinv = (a.transpose() * a).inverse() * a.transpose();
    m_w.resize(static_cast<std::size_t>(bins));
    for (int b = 0; b < bins; ++b) m_w[static_cast<std::size_t>(b)] = pinv(0, b) / h;  // counts -> density
  }

  /// Z of this configuration. Pairs are found through cells one (D_max (1 + eps_max)) wide.
  template <int Dim, class S>
  double sample(const hard_sphere_system<Dim, S>& sys) const {
    std::vector<double> counts(static_cast<std::size_t>(m_bins), 0.0);
    const S reach = sys.max_diameter() * S(1 + m_eps);
    const auto& l = sys.box().lengths();
    std::array<int, Dim> n{};
    int total = 1;
    for (int k = 0; k < Dim; ++k) {
      n[k] = std::max(1, static_cast<int>(std::floor(l[k] / reach)));
      total *= n[k];
    }
    std::vector<std::vector<index_type>> cells(static_cast<std::size_t>(total));
    std::vector<std::array<int, Dim>> coord(static_cast<std::size_t>(sys.size()));
    auto flat = [&](const std::array<int, Dim>& c) {
      int f = 0;
      for (int k = Dim - 1; k >= 0; --k) f = f * n[k] + c[k];
      return f;
    };
    const auto& x = sys.positions();
    for (index_type i = 0; i < sys.size(); ++i) {
      auto& c = coord[static_cast<std::size_t>(i)];
      for (int k = 0; k < Dim; ++k) {
        S s = x(k, i) / l[k];
        s -= std::floor(s);
        c[k] = std::min(n[k] - 1, std::max(0, static_cast<int>(s * n[k])));
      }
      cells[static_cast<std::size_t>(flat(c))].push_back(i);
    }
    std::vector<int> seen;
    const double h = m_eps / m_bins;
    for (index_type i = 0; i < sys.size(); ++i) {
      seen.clear();
      const auto& c = coord[static_cast<std::size_t>(i)];
      for (int o = 0; o < (Dim == 3 ? 27 : 9); ++o) {
        std::array<int, Dim> c2;
        int rem = o;
        for (int k = 0; k < Dim; ++k) { c2[k] = ((c[k] + rem % 3 - 1) % n[k] + n[k]) % n[k]; rem /= 3; }
        const int f = flat(c2);
        if (std::find(seen.begin(), seen.end(), f) != seen.end()) continue;
        seen.push_back(f);
        for (index_type j : cells[static_cast<std::size_t>(f)]) {
          if (j <= i) continue;
          const double r = std::sqrt(double(sys.box().minimum_image((x.col(i) - x.col(j)).eval()).squaredNorm()));
          const double gap = r / double(sys.pair_diameter(i, j)) - 1;
          if (gap >= 0 && gap < m_eps) counts[std::min(static_cast<std::size_t>(gap / h), counts.size() - 1)] += 1;
        }
      }
    }
    double density = 0;
    for (std::size_t b = 0; b < counts.size(); ++b) density += m_w[b] * counts[b];
    return 1 + density / (double(Dim) * double(sys.size()));
  }

 private:
  double m_eps;
  int m_bins;
  std::vector<double> m_w;
};

}  // namespace jampack
