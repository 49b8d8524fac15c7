#pragma once
/// \file
/// Steady states of a strain path and the stress overshoot before them. A series y(gamma) is in
/// steady state over a late window [gamma_start, gamma_end] when it no longer drifts: the
/// change of its least-squares line across the window is within two standard errors. The
/// standard error comes from block averages (successive AQS steps are strongly correlated, so
/// the naive sigma / sqrt(n) is far too small). Across samples, the per-sample window means are
/// averaged and their scatter gives the error.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "../core/error.hpp"

namespace jampack {

struct steady_value {
  double mean = std::numeric_limits<double>::quiet_NaN();
  double sem = std::numeric_limits<double>::quiet_NaN();    ///< block standard error
  double drift = std::numeric_limits<double>::quiet_NaN();  ///< fitted change across the window
  long points = 0;
  bool steady() const noexcept { return points >= 2 && std::abs(drift) <= 2 * sem + 1e-300; }
};

/// Window mean of y over gamma >= gamma_start, with a `blocks`-block standard error and the drift.
inline steady_value steady_window(const std::vector<double>& gamma, const std::vector<double>& y,
                                  double gamma_start, int blocks = 5) {
  if (gamma.size() != y.size()) detail::throw_invalid("steady state: ", gamma.size(), " strains but ", y.size(), " values");
  if (blocks < 2) detail::throw_invalid("steady state: block count is ", blocks, "; it must be >= 2");
  std::vector<double> g, v;
  for (std::size_t k = 0; k < gamma.size(); ++k)
    if (gamma[k] >= gamma_start) { g.push_back(gamma[k]); v.push_back(y[k]); }
  steady_value out;
  out.points = static_cast<long>(v.size());
  if (v.size() < 2) return out;
  const double n = double(v.size());
  double gm = 0, ym = 0;
  for (std::size_t k = 0; k < v.size(); ++k) { gm += g[k]; ym += v[k]; }
  gm /= n;
  ym /= n;
  double sgy = 0, sgg = 0;
  for (std::size_t k = 0; k < v.size(); ++k) { sgy += (g[k] - gm) * (v[k] - ym); sgg += (g[k] - gm) * (g[k] - gm); }
  out.mean = ym;
  out.drift = sgg > 0 ? sgy / sgg * (g.back() - g.front()) : 0.0;
  const auto nb = static_cast<std::size_t>(std::min<long>(blocks, out.points));
  std::vector<double> means(nb, 0.0);
  for (std::size_t b = 0; b < nb; ++b) {
    const std::size_t lo = b * v.size() / nb, hi = (b + 1) * v.size() / nb;
    for (std::size_t k = lo; k < hi; ++k) means[b] += v[k];
    means[b] /= double(hi - lo);
  }
  double s = 0;
  for (double m : means) s += (m - ym) * (m - ym);
  out.sem = nb > 1 ? std::sqrt(s / double(nb - 1) / double(nb)) : 0.0;
  return out;
}

/// Mean and standard error of per-sample values (e.g. window means of independent runs).
inline steady_value sample_mean(const std::vector<double>& values) {
  steady_value out;
  out.points = static_cast<long>(values.size());
  if (values.empty()) return out;
  double m = 0;
  for (double a : values) m += a;
  m /= double(values.size());
  double s = 0;
  for (double a : values) s += (a - m) * (a - m);
  out.mean = m;
  out.sem = values.size() > 1 ? std::sqrt(s / double(values.size() - 1) / double(values.size())) : 0.0;
  out.drift = 0;
  return out;
}

/// Location and height of the maximum of y(gamma): the stress (or friction) overshoot.
struct peak {
  double gamma = std::numeric_limits<double>::quiet_NaN();
  double value = std::numeric_limits<double>::quiet_NaN();
};

inline peak find_peak(const std::vector<double>& gamma, const std::vector<double>& y) {
  peak p;
  for (std::size_t k = 0; k < y.size() && k < gamma.size(); ++k)
    if (std::isnan(p.value) || y[k] > p.value) { p.value = y[k]; p.gamma = gamma[k]; }
  return p;
}

/// The steady state of a constant-volume or constant-pressure run.
struct steady_state_summary {
  steady_value phi, pressure, shear_stress, mu;
  peak stress_peak, mu_peak;
  bool reached() const noexcept { return phi.steady() && pressure.steady() && shear_stress.steady() && mu.steady(); }
};

inline steady_state_summary steady_state(const std::vector<double>& gamma, const std::vector<double>& phi,
                                         const std::vector<double>& pressure, const std::vector<double>& shear,
                                         const std::vector<double>& mu, double gamma_start, int blocks = 5) {
  steady_state_summary s;
  s.phi = steady_window(gamma, phi, gamma_start, blocks);
  s.pressure = steady_window(gamma, pressure, gamma_start, blocks);
  s.shear_stress = steady_window(gamma, shear, gamma_start, blocks);
  s.mu = steady_window(gamma, mu, gamma_start, blocks);
  s.stress_peak = find_peak(gamma, shear);
  s.mu_peak = find_peak(gamma, mu);
  return s;
}

}  // namespace jampack
