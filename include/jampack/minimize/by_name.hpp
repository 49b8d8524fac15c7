#pragma once
/// \file
/// Minimizers chosen at run time, for programs and scripts. The one table of names: adding a
/// minimizer adds its header and one line here.

#include <string>

#include "../core/error.hpp"
#include "conjugate_gradient.hpp"
#include "fallback.hpp"
#include "fire.hpp"
#include "fire2.hpp"

namespace jampack {

/// The names with_minimizer_named accepts, as an error message lists them.
inline constexpr const char* minimizer_names = "fire, fire2 or cg";

inline bool is_minimizer_name(const std::string& name) { return name == "fire" || name == "fire2" || name == "cg"; }

/// Calls body(minimizer) with the minimizer named `name` at its default parameters except the
/// iteration limit; "cg" is conjugate_gradient continued by FIRE where it stalls, which the
/// results count as `fallbacks`. Throws invalid_input naming an unknown name.
template <class Body>
decltype(auto) with_minimizer_named(const std::string& name, long max_iterations, Body&& body) {
  if (!(max_iterations > 0)) detail::throw_invalid("iteration limit is ", max_iterations, "; it must be > 0");
  if (name == "fire") {
    fire_parameters p;
    p.max_iterations = max_iterations;
    fire m(p);
    return body(m);
  }
  if (name == "fire2") {
    fire2_parameters p;
    p.max_iterations = max_iterations;
    fire2 m(p);
    return body(m);
  }
  if (name == "cg") {  // continued by FIRE where its line search stalls, and counted (fallback.hpp)
    cg_parameters p;
    p.max_iterations = max_iterations;
    fire_parameters f;
    f.max_iterations = max_iterations;
    auto m = with_fallback(conjugate_gradient(p), fire(f));
    return body(m);
  }
  detail::throw_invalid("minimizer is '", name, "'; choose ", minimizer_names);
}

}  // namespace jampack
