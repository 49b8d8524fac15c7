#pragma once
/// \file
/// Structural relaxation of hard spheres: the self-intermediate scattering function
///   F_s(k, t) = (1 / N) sum_i < cos(k . (r_i(t) - r_i(0))) >,
/// with k along each axis in turn (the three, or two, estimates averaged), from unwrapped
/// displacements, at the wavenumber of the first peak of the static structure factor
///   S(k) = |sum_i exp(i k . r_i)|^2 / N   (k = 2 pi n / L, n integer, averaged over shells),
/// and the relaxation time tau_alpha: the first time F_s falls to 1/e (linear interpolation
/// between samples). measure_relaxation runs one method (EDMD, swap MC or their hybrid) on a
/// state and samples F_s at fixed steps of its own unit (EDMD time, MC sweeps, hybrid cycles),
/// with the CPU time at each sample, so that methods compare in their units and in seconds.

#include <array>
#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "../core/error.hpp"
#include "edmd.hpp"
#include "hybrid.hpp"
#include "sampling.hpp"
#include "swap_mc.hpp"
#include "system.hpp"

namespace jampack {

/// S(k) along the axes, averaged over them, at k = 2 pi n / L for n = 1 .. n_max (cube or
/// square box). Returns (k, S(k)) pairs.
template <int Dim, class S>
std::vector<std::pair<double, double>> structure_factor_axes(const hard_sphere_system<Dim, S>& sys, int n_max) {
  std::vector<std::pair<double, double>> out;
  const double l = double(sys.box().lengths()[0]);
  for (int n = 1; n <= n_max; ++n) {
    const double k = 2 * std::numbers::pi * n / l;
    double s = 0;
    for (int a = 0; a < Dim; ++a) {
      double re = 0, im = 0;
      for (index_type i = 0; i < sys.size(); ++i) {
        re += std::cos(k * double(sys.positions()(a, i)));
        im += std::sin(k * double(sys.positions()(a, i)));
      }
      s += (re * re + im * im) / double(sys.size());
    }
    out.emplace_back(k, s / Dim);
  }
  return out;
}

/// The first peak of S(k), averaged over shells: every k = 2 pi n / L (n integer, one of each
/// pair +-n) with k_min <= |k| <= k_max, grouped by round(|n|); the shell of the largest mean
/// S wins and its S-weighted mean |k| is returned (for a lattice: exactly its reciprocal
/// vector). Cost O(N (k_max L / 2 pi)^Dim): meant for the small boxes of relaxation runs.
/// (The axes alone, three vectors per k, are far too noisy to find a liquid's peak.)
template <int Dim, class S>
double first_peak_wavenumber(const hard_sphere_system<Dim, S>& sys, double k_min = 4, double k_max = 10) {
  const double l = double(sys.box().lengths()[0]);
  const double dk = 2 * std::numbers::pi / l;
  const int n_max = static_cast<int>(std::floor(k_max / dk));
  std::vector<double> sum_s(static_cast<std::size_t>(n_max) + 2, 0), sum_sk(sum_s.size(), 0), count(sum_s.size(), 0);
  std::array<int, 3> n{};
  const int z_max = Dim == 3 ? n_max : 0;
  for (n[0] = -n_max; n[0] <= n_max; ++n[0])
    for (n[1] = -n_max; n[1] <= n_max; ++n[1])
      for (n[2] = 0; n[2] <= z_max; ++n[2]) {
        // one of each pair +-n: the last nonzero component positive
        const int last = n[Dim - 1] != 0 ? n[Dim - 1] : (n[1] != 0 ? n[1] : n[0]);
        if (last <= 0) continue;
        double n2 = 0;
        for (int a = 0; a < Dim; ++a) n2 += double(n[a]) * double(n[a]);
        const double k = dk * std::sqrt(n2);
        if (k < k_min || k > k_max) continue;
        double re = 0, im = 0;
        for (index_type i = 0; i < sys.size(); ++i) {
          double phase = 0;
          for (int a = 0; a < Dim; ++a) phase += dk * n[a] * double(sys.positions()(a, i));
          re += std::cos(phase);
          im += std::sin(phase);
        }
        const double s = (re * re + im * im) / double(sys.size());
        const auto shell = static_cast<std::size_t>(std::lround(std::sqrt(n2)));
        sum_s[shell] += s;
        sum_sk[shell] += s * k;
        count[shell] += 1;
      }
  std::size_t best = 0;
  for (std::size_t b = 1; b < sum_s.size(); ++b)
    if (count[b] > 0 && (count[best] == 0 || sum_s[b] / count[b] > sum_s[best] / count[best])) best = b;
  if (count[best] == 0 || !(sum_s[best] > 0)) detail::throw_invalid("no wavenumber 2 pi |n| / L lies in [", k_min, ", ", k_max, "] for L = ", l);
  return sum_sk[best] / sum_s[best];
}

/// F_s(k, t) from a reference configuration; positions are unwrapped by adding, at each
/// sample, the minimum image of the change since the previous sample (so no particle may move
/// more than half a box between samples).
template <int Dim, class S>
class self_scattering {
 public:
  self_scattering(const hard_sphere_system<Dim, S>& sys, double k) : m_k(k), m_last(sys.positions()), m_disp(Dim, sys.size()) {
    if (!(k > 0)) detail::throw_invalid("wavenumber is ", k, "; it must be > 0");
    m_disp.setZero();
  }
  /// F_s at the system's present configuration.
  double sample(const hard_sphere_system<Dim, S>& sys) {
    double f = 0;
    for (index_type i = 0; i < sys.size(); ++i) {
      const vector_t<Dim, S> step = sys.box().minimum_image((sys.positions().col(i) - m_last.col(i)).eval());
      m_disp.col(i) += step;
      for (int a = 0; a < Dim; ++a) f += std::cos(m_k * double(m_disp(a, i)));
    }
    m_last = sys.positions();
    return f / (double(Dim) * double(sys.size()));
  }
  double wavenumber() const noexcept { return m_k; }

 private:
  double m_k;
  positions_t<Dim, S> m_last, m_disp;
};

struct relaxation_parameters {
  hard_sphere_method method = hard_sphere_method::edmd;  ///< edmd, swap or hybrid (mc: local MC)
  double k = 0;               ///< wavenumber (0: the first peak of S(k) of the start)
  double every = 1;           ///< sample step: EDMD time, MC sweeps or hybrid cycles
  long max_samples = 1000;    ///< stop here if F_s has not fallen to 1/e
  double p_swap = 0.2;
  double andersen_rate = 0.1;
  double md_time_per_cycle = 1.0;  ///< hybrid: EDMD time per cycle (one sweep each)
  long adapt_sweeps = 100;    ///< MC step adaptation before the clock starts (swap, hybrid)
  std::uint64_t seed = 1;
};

struct relaxation_result {
  double k = 0;
  std::string unit;            ///< "time" (EDMD), "sweeps" (MC), "cycles" (hybrid)
  std::vector<double> t, fs, cpu_seconds;  ///< samples, t = 0 included (F_s = 1)
  double tau = std::numeric_limits<double>::quiet_NaN();              ///< first 1/e crossing, in `unit`
  double tau_cpu_seconds = std::numeric_limits<double>::quiet_NaN();  ///< the same in CPU seconds
  bool reached() const noexcept { return std::isfinite(tau); }
};

/// Runs the method from the system's state, sampling F_s every `every` units until it falls
/// below 1/e (then tau by interpolation) or max_samples. Throws invalid_input on bad parameters
/// and if an EDMD segment reports an overlap.
template <int Dim, class S>
relaxation_result measure_relaxation(hard_sphere_system<Dim, S>& sys, const relaxation_parameters& p) {
  if (!(p.every > 0)) detail::throw_invalid("sample step is ", p.every, "; it must be > 0");
  if (p.max_samples < 1) detail::throw_invalid("max_samples is ", p.max_samples, "; it must be >= 1");
  relaxation_result out;
  const bool md = p.method == hard_sphere_method::edmd, hyb = p.method == hard_sphere_method::hybrid;
  const long steps = md ? 0 : static_cast<long>(std::llround(p.every));
  if (!md && (steps < 1 || double(steps) != p.every)) detail::throw_invalid("sample step is ", p.every, "; MC and hybrid need a whole number of sweeps or cycles");
  out.unit = md ? "time" : (hyb ? "cycles" : "sweeps");
  edmd_parameters ep;
  ep.andersen_rate = p.andersen_rate;
  ep.seed = p.seed;
  swap_mc_parameters mp;
  mp.p_swap = p.method == hard_sphere_method::mc ? 0.0 : p.p_swap;
  mp.seed = p.seed + 1;
  hybrid_parameters hp;
  hp.md = ep;
  hp.mc = mp;
  hp.md_time = p.md_time_per_cycle;
  hp.mc_sweeps = 1;
  out.k = p.k > 0 ? p.k : first_peak_wavenumber(sys);  // of the start, before any adaptation
  // one driver per method; MC adapts its step before the clock starts
  std::unique_ptr<edmd<Dim, S>> md_driver;
  std::unique_ptr<swap_mc<Dim, S>> mc_driver;
  std::unique_ptr<hybrid<Dim, S>> hyb_driver;
  if (md) md_driver = std::make_unique<edmd<Dim, S>>(sys, ep);
  else if (hyb) { hyb_driver = std::make_unique<hybrid<Dim, S>>(sys, hp); hyb_driver->mc().adapt(p.adapt_sweeps); }
  else { mc_driver = std::make_unique<swap_mc<Dim, S>>(sys, mp); mc_driver->adapt(p.adapt_sweeps); }
  self_scattering<Dim, S> fs(sys, out.k);
  const std::clock_t c0 = std::clock();
  out.t.push_back(0);
  out.fs.push_back(fs.sample(sys));
  out.cpu_seconds.push_back(0);
  const double target = std::exp(-1.0);
  for (long s = 1; s <= p.max_samples; ++s) {
    if (md) {
      edmd_stop stop;
      stop.time = p.every;
      const auto r = md_driver->run(stop);
      if (!r.ok()) detail::throw_invalid("EDMD stopped: ", to_string(r.status));
    } else if (hyb) {
      const auto r = hyb_driver->run(steps);
      if (r.md_status == edmd_status::overlap) detail::throw_invalid("the hybrid's EDMD reported an overlap");
    } else {
      mc_driver->run(steps);
    }
    out.t.push_back(double(s) * p.every);
    out.fs.push_back(fs.sample(sys));
    out.cpu_seconds.push_back(double(std::clock() - c0) / CLOCKS_PER_SEC);
    const std::size_t b = out.fs.size() - 1;
    if (out.fs[b] < target) {
      const double w = (out.fs[b - 1] - target) / (out.fs[b - 1] - out.fs[b]);
      out.tau = out.t[b - 1] + w * (out.t[b] - out.t[b - 1]);
      out.tau_cpu_seconds = out.cpu_seconds[b - 1] + w * (out.cpu_seconds[b] - out.cpu_seconds[b - 1]);
      break;
    }
  }
  return out;
}

}  // namespace jampack
