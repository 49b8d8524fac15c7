#pragma once
/// \file
/// Sample averages of strain paths, the way the paper's SI defines its steady states: the
/// curves of independent samples sheared with one strain step are averaged step by step,
/// <phi>(gamma) = mean over samples of phi_k(gamma), with the standard error of that mean at each
/// strain; the steady state is then read off the averaged curve, and is declared reached when
/// the drift of <phi> (its fitted change) across the last Delta gamma is below a tolerance
/// (SI: 2e-4 over Delta gamma = 0.2). The error of a steady-state value is the scatter of the
/// samples' own window means (independent samples), not the block error of the averaged curve.

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <utility>
#include <vector>

#include "../core/error.hpp"
#include "series.hpp"
#include "steady_state.hpp"

namespace jampack {

/// Step-by-step mean and standard error over samples of their strain series.
struct averaged_series {
  strain_series mean;  ///< gamma and the sample means at each step
  strain_series sem;   ///< gamma and the standard errors of those means (0 for one sample)
  std::size_t samples = 0;
  std::size_t size() const noexcept { return mean.size(); }
};

namespace detail {
/// The members of strain_series that carry values (gamma is the common grid).
inline constexpr std::vector<double> strain_series::* averaged_members[] = {&strain_series::phi, &strain_series::pressure,
                                                                            &strain_series::shear_stress, &strain_series::mu};

/// Throws unless sample s shares the strain grid of sample 0 on the first n steps.
inline void check_common_grid(const strain_series& first, const strain_series& other, std::size_t s, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const double a = first.gamma[i], b = other.gamma[i];
    if (std::abs(a - b) > 1e-9 * std::max(1.0, std::abs(a)))
      throw_invalid("sample average: sample ", s, " has gamma ", b, " at step ", i, " where sample 0 has ", a,
                    "; the samples must be sheared with one strain step");
  }
}
}  // namespace detail

/// The step-by-step average of `runs` over their common steps (a run that ended early, e.g. by
/// a failed relaxation, shortens the average to its length: the caller says so). Throws when
/// there are no runs or their strain grids differ.
inline averaged_series average_series(const std::vector<strain_series>& runs) {
  if (runs.empty()) detail::throw_invalid("sample average: no samples");
  std::size_t n = runs.front().size();
  for (const auto& r : runs) n = std::min(n, r.size());
  for (std::size_t s = 1; s < runs.size(); ++s) detail::check_common_grid(runs.front(), runs[s], s, n);
  averaged_series out;
  out.samples = runs.size();
  out.mean.gamma.assign(runs.front().gamma.begin(), runs.front().gamma.begin() + std::ptrdiff_t(n));
  out.sem.gamma = out.mean.gamma;
  std::vector<double> at(runs.size());
  for (auto member : detail::averaged_members) {
    (out.mean.*member).resize(n);
    (out.sem.*member).resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t s = 0; s < runs.size(); ++s) at[s] = (runs[s].*member)[i];
      const auto m = sample_mean(at);
      (out.mean.*member)[i] = m.mean;
      (out.sem.*member)[i] = m.sem;
    }
  }
  return out;
}

/// A steady-state value of the sample average: the mean of the averaged curve over the window,
/// its error from the samples' window means, and the drift of the averaged curve across the
/// window.
struct averaged_steady_value {
  double mean = std::numeric_limits<double>::quiet_NaN();
  double sem = std::numeric_limits<double>::quiet_NaN();    ///< standard error over the samples' window means
  double drift = std::numeric_limits<double>::quiet_NaN();  ///< fitted change of the averaged curve across the window
};

/// The steady state of the average over the window [gamma_end - window, gamma_end]: for each
/// quantity, the averaged curve's window mean and drift, and the error over samples.
struct averaged_steady_state {
  averaged_steady_value phi, pressure, shear_stress, mu;
  double from = 0, to = 0;  ///< the window in strain (from: the first step where the run is shorter)
  bool complete = false;    ///< the run covers the whole window asked for
  std::size_t samples = 0;
  /// SI's criterion: |drift of <phi>| across a complete window below `tolerance` (SI: 2e-4
  /// over 0.2).
  bool reached(double tolerance) const noexcept { return complete && std::abs(phi.drift) < tolerance; }
  /// At constant volume phi is fixed and the pressure carries the approach: steady when the
  /// window is complete and the drift of <P> across it is within two standard errors over samples.
  bool pressure_steady() const noexcept { return complete && std::abs(pressure.drift) <= 2 * pressure.sem; }
};

/// The averaged steady state of `runs` over the last `window` of strain of their common steps.
inline averaged_steady_state averaged_steady(const std::vector<strain_series>& runs, double window) {
  if (!(window > 0)) detail::throw_invalid("sample average: steady-state window is ", window, "; it must be > 0");
  const auto avg = average_series(runs);
  averaged_steady_state out;
  out.samples = avg.samples;
  if (avg.size() < 2) return out;
  out.to = avg.mean.gamma.back();
  out.complete = out.to - window >= avg.mean.gamma.front() - 1e-12;
  out.from = std::max(out.to - window, avg.mean.gamma.front());
  const auto curve = avg.mean.steady(out.from);
  const std::pair<averaged_steady_value averaged_steady_state::*, steady_value steady_state_summary::*> fields[] = {
      {&averaged_steady_state::phi, &steady_state_summary::phi},
      {&averaged_steady_state::pressure, &steady_state_summary::pressure},
      {&averaged_steady_state::shear_stress, &steady_state_summary::shear_stress},
      {&averaged_steady_state::mu, &steady_state_summary::mu}};
  std::vector<std::vector<double>> per_sample(4);
  for (const auto& r : runs) {
    strain_series cut = r;  // the common steps only, so every sample has the same window
    for (auto member : detail::averaged_members) (cut.*member).resize(avg.size());
    cut.gamma.resize(avg.size());
    const auto s = cut.steady(out.from);
    for (std::size_t f = 0; f < 4; ++f) per_sample[f].push_back((s.*(fields[f].second)).mean);
  }
  for (std::size_t f = 0; f < 4; ++f) {
    auto& v = out.*(fields[f].first);
    v.mean = (curve.*(fields[f].second)).mean;
    v.drift = (curve.*(fields[f].second)).drift;
    v.sem = sample_mean(per_sample[f]).sem;
  }
  return out;
}

/// The averaged curve as CSV: gamma, samples, then mean and standard error of phi, pressure,
/// shear stress and mu at each step (max_digits10 digits).
inline void write_average_csv(std::ostream& o, const averaged_series& a) {
  o << "gamma,samples,phi,phi_sem,pressure,pressure_sem,shear_stress,shear_stress_sem,mu,mu_sem\n";
  o.precision(std::numeric_limits<double>::max_digits10);
  for (std::size_t i = 0; i < a.size(); ++i) {
    o << a.mean.gamma[i] << ',' << a.samples;
    for (auto member : detail::averaged_members) o << ',' << (a.mean.*member)[i] << ',' << (a.sem.*member)[i];
    o << '\n';
  }
}

}  // namespace jampack
