#pragma once
/// \file
/// Progress of one minimization, for long relaxations (a random start at N = 1e6 takes tens of
/// minutes). The driver hands a `minimize_progress` to a progress observer after every
/// iteration; the observer decides what, if anything, to do with it (a rate-limited line on
/// stderr, a log, a GUI). `with_progress(minimizer, observer)` makes a minimizer that reports,
/// usable wherever a minimizer is, so every protocol reports its relaxations without knowing.
///
/// \code
///   jampack::progress_printer print(stderr, 1e-14);  // a line every 5 s of a long minimization
///   auto reporting = jampack::with_progress(jampack::fire{}, print);
///   auto out = jampack::relax(scene, x, reporting, jampack::max_force_below{1e-14});
/// \endcode

#include <chrono>
#include <cmath>
#include <cstdio>

#include "concepts.hpp"

namespace jampack {

/// One iteration of a running minimization, as its observer sees it.
template <class S>
struct minimize_progress {
  const char* minimizer;  ///< the minimizer's name()
  long iteration;         ///< iterations so far (0: the starting state, evaluated)
  long evaluations;       ///< the objective's evaluations so far (since it was made, which may be before this run)
  S value;                ///< the objective now
  S residual;             ///< the residual the driver watches (max force component)
};

/// Observes the progress of a minimization; called once per iteration, so it must be cheap.
template <class P, class S>
concept ProgressObserver = requires(P& p, const minimize_progress<S>& m) { p(m); };

/// Reports nothing; the default of the driver, compiled away.
struct no_progress {
  template <class S>
  constexpr void operator()(const minimize_progress<S>&) const noexcept {}
};

/// A minimizer that reports the progress of each minimization to `observer` (held by
/// reference: it must outlive the minimizer). Same name and results as the minimizer it wraps.
template <class M, class P>
class progress_reporting {
 public:
  progress_reporting(M minimizer, P& observer) : m_minimizer(minimizer), m_observer(&observer) {}
  static constexpr const char* name() noexcept { return M::name(); }
  const M& inner() const noexcept { return m_minimizer; }

  template <Objective O, ConvergencePolicy<O> Conv>
  [[nodiscard]] minimize_result<typename O::scalar_type> minimize(O& obj, const Conv& conv) const {
    return m_minimizer.minimize(obj, conv, *m_observer);
  }

 private:
  M m_minimizer;
  P* m_observer;
};

/// The minimizer `m`, reporting to `observer`.
template <class M, class P>
progress_reporting<M, P> with_progress(M m, P& observer) {
  return progress_reporting<M, P>(m, observer);
}

/// A progress observer that prints one line to `out` once a minimization has run for `every_s`
/// seconds, then every `every_s` seconds: iteration, evaluations of this run, residual, value, the rate, and
/// the iterations left to reach `target` at the residual's recent rate of decay (when it decays).
/// Short minimizations (the AQS steps of a small system) print nothing.
class progress_printer {
 public:
  explicit progress_printer(std::FILE* out, double target, double every_s = 5, const char* label = "jampack")
      : m_out(out), m_target(target), m_every(every_s), m_label(label) {}

  template <class S>
  void operator()(const minimize_progress<S>& p) {
    if (p.iteration == 0) {  // a new minimization
      m_start = m_last = clock::now();
      m_last_iteration = 0;
      m_last_log = std::log10(double(p.residual));
      m_first_evaluation = p.evaluations;
      return;
    }
    if ((p.iteration & 15) != 0) return;  // the clock is read every 16 iterations
    const auto now = clock::now();
    if (seconds(now - m_start) < m_every || seconds(now - m_last) < m_every) return;
    print(p.minimizer, p.iteration, p.evaluations - m_first_evaluation + 1, double(p.residual), double(p.value), now);
  }

 private:
  using clock = std::chrono::steady_clock;
  static double seconds(clock::duration d) { return std::chrono::duration<double>(d).count(); }

  void print(const char* name, long it, long evals, double residual, double value, clock::time_point now) {
    const double dt = seconds(now - m_last), decades = m_last_log - std::log10(residual);
    const double per_decade = decades > 0 ? double(it - m_last_iteration) / decades : NAN;
    const double left = residual > m_target ? per_decade * std::log10(residual / m_target) : 0;
    std::fprintf(m_out, "[%s %s %.0fs] iteration %ld evaluations %ld max|f| %.3e value %.12e (%.0f it/s)", m_label, name,
                 seconds(now - m_start), it, evals, residual, value, double(it - m_last_iteration) / dt);
    if (std::isfinite(left)) std::fprintf(m_out, ", about %.0f iterations to %.1e\n", left, m_target);
    else std::fprintf(m_out, ", residual not decaying\n");
    m_last = now;
    m_last_iteration = it;
    m_last_log = std::log10(residual);
  }

  std::FILE* m_out;
  double m_target, m_every;
  const char* m_label;
  clock::time_point m_start{}, m_last{};
  long m_last_iteration = 0, m_first_evaluation = 0;
  double m_last_log = 0;
};

}  // namespace jampack
