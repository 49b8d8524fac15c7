#pragma once
/// \file
/// The paper's size distributions by name, for programs and scripts that choose them at run
/// time: "mono" (diameter 1), "bd" (1.0 / 1.4, 50:50), "pd" (P(D) ~ D^-3, mean 1).

#include <cstdint>
#include <string>

#include "../core/error.hpp"
#include "bidisperse.hpp"
#include "monodisperse.hpp"
#include "polydisperse.hpp"

namespace jampack {

/// The names with_sizes_named accepts, as an error message lists them.
inline constexpr const char* size_distribution_names = "mono, bd or pd";

/// Calls body(sizes) with the distribution named `name` for n particles; the PD diameters are
/// drawn from `seed` (the stream seed ^ 0x5eed, apart from the positions' stream).
template <class S, class Body>
decltype(auto) with_sizes_named(const std::string& name, index_type n, std::uint64_t seed, Body&& body) {
  if (name == "mono") return body(monodisperse<S>{});
  if (name == "bd") return body(bidisperse<S>(n));
  if (name == "pd") return body(paper_polydisperse<S>(n, seed ^ 0x5eedULL));
  detail::throw_invalid("size distribution is '", name, "'; choose ", size_distribution_names);
}

}  // namespace jampack
