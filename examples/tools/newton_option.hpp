#pragma once
// `--minimizer newton` for the study programs that minimize at fixed volume only
// (trace-relaxation, linear-response): Newton-Raphson with the Hessian factorized in double
// (minimize/newton.hpp), continued by FIRE where it stalls (the summary's fallbacks count it).
// The run-time table of minimizers (minimize/by_name.hpp) leaves Newton out: the protocols
// minimize enthalpies too, which Newton does not polish.

#include "run_options.hpp"

#include <jampack/minimize/newton.hpp>

namespace tools {

inline constexpr const char* minimizer_or_newton_help =
    "fire (recommended) | fire2 | cg | newton (a polish from a minimum, e.g. of a lower precision; "
    "continued by FIRE where it stalls)";

/// Calls body(minimizer) with Newton (continued by FIRE) for --minimizer newton, else as
/// with_minimizer does.
template <class Body>
int with_minimizer_or_newton(const po::variables_map& vm, Body&& body) {
  if (vm["minimizer"].as<std::string>() != "newton") return with_minimizer(vm, body);
  const long limit = vm["max-iterations"].as<long>();
  if (!(limit > 0)) jampack::detail::throw_invalid("iteration limit is ", limit, "; it must be > 0");
  jampack::newton_parameters np;
  np.max_iterations = std::min(limit, np.max_iterations);
  jampack::fire_parameters fp;
  fp.max_iterations = limit;
  auto m = jampack::with_fallback(jampack::newton(np), jampack::fire(fp));
  return body(m);
}

}  // namespace tools
