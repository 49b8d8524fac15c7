#pragma once
// Packings for the benchmarks: 3D BD harmonic spheres (1.0 / 1.4, 50:50) at phi = 0.66, in a
// cubic Lees-Edwards box at zero strain, spatially sorted as random_packing sorts them.
//
//   random:  uniform positions, overlapping and unrelaxed (about 2.5 contacts per particle);
//   relaxed: the same relaxed by FIRE to max |f| < 1e-10 (about 3.4 contacts per particle,
//            rattlers included), as a minimizer or an AQS step sees it. A relaxed packing of
//            N0 = 1000 or 2000 particles is made once per process and, for larger N = N0 k^3,
//            tiled k x k x k times: the images of a force-balanced periodic packing are
//            force-balanced, so the tiled packing is relaxed too (with a period L0 that the
//            timing cannot see).
//   relaxed_pd: the paper's PD model (dispersity/polydisperse.hpp) at the same phi, N = 2000,
//            relaxed by FIRE the same way (per-particle diameters: the packed kernel's other layout).

#include <jampack/jampack.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>

namespace jb {

using namespace jampack;

template <class S>
using box3 = lees_edwards_box<3, S>;

template <class S, class Sizes = bidisperse<S>>
struct packing {
  box3<S> box;
  Sizes sizes;
  positions_t<3, S> x;
};

/// p relaxed in place by FIRE to max |f| < 1e-10 (harmonic, skin 0.1); says so where it is not.
template <class Sizes>
void relax(packing<double, Sizes>& p) {
  scene sc(harmonic<>{}, p.sizes, p.box, verlet_list<3>(0.1));
  energy_objective obj(sc, p.x);
  const auto res = fire{}.minimize(obj, max_force_below{1e-10});
  if (!res.converged())
    std::fprintf(stderr, "bench: FIRE relaxation of %ld %s particles ended %s at max |f| %.3g\n",
                 static_cast<long>(p.x.cols()), Sizes::name(), to_string(res.status), static_cast<double>(res.max_force));
}

template <class S>
packing<S> random_bd(index_type n, std::uint64_t seed = 1) {
  auto p = random_packing<box3<S>>(bidisperse<S>(n), n, S(0.66), seed);
  return {p.box, p.sizes, p.x};
}

/// FIRE-relaxed packing of n0 particles (cached per process).
inline const packing<double>& relaxed_cell(index_type n0) {
  static std::map<index_type, packing<double>> cache;
  auto it = cache.find(n0);
  if (it != cache.end()) return it->second;
  packing<double> p = random_bd<double>(n0, 1);
  relax(p);
  return cache.emplace(n0, std::move(p)).first->second;
}

/// The paper's PD model at phi = 0.66, n particles, relaxed (cached per process).
inline const packing<double, polydisperse<double>>& relaxed_pd(index_type n) {
  static std::map<index_type, packing<double, polydisperse<double>>> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  auto r = random_packing<box3<double>>(paper_polydisperse<double>(n, 1), n, 0.66, 1);
  packing<double, polydisperse<double>> p{r.box, r.sizes, r.x};
  relax(p);
  return cache.emplace(n, std::move(p)).first->second;
}

/// A relaxed packing of n = n0 k^3 particles, n0 = 2000 if n = 2000, else 1000.
template <class S = double>
packing<S> relaxed_bd(index_type n) {
  const index_type n0 = n == 2000 ? 2000 : 1000;
  const int k = static_cast<int>(std::lround(std::cbrt(double(n) / n0)));
  if (index_type(k) * k * k * n0 != n)
    throw std::invalid_argument("relaxed_bd: N must be 2000 or 1000 k^3, not " + std::to_string(n));
  const packing<double>& c = relaxed_cell(n0);
  const double l0 = c.box.lengths()[0];
  positions_t<3, S> x(3, n);
  std::vector<std::uint8_t> types(static_cast<std::size_t>(n));
  index_type q = 0;
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b)
      for (int e = 0; e < k; ++e)
        for (index_type i = 0; i < n0; ++i, ++q) {
          for (int d = 0; d < 3; ++d) x(d, q) = S(c.x(d, i) + l0 * (d == 0 ? a : d == 1 ? b : e));
          types[static_cast<std::size_t>(q)] = c.sizes.type(i);
        }
  box3<S> box(vector_t<3, S>::Constant(S(l0 * k)));
  bidisperse<S> sizes(std::move(types), S(1), S(1.4));
  if (k > 1) apply_order(x, sizes, spatial_order(box, x, sizes.max_diameter()));
  return {box, std::move(sizes), std::move(x)};
}

}  // namespace jb
