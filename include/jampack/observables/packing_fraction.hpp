#pragma once
/// \file
/// Packing fraction phi = (1/V) sum_i v_d(D_i / 2), v_3(R) = 4 pi R^3 / 3, v_2(R) = pi R^2.

#include "../core/scalar.hpp"

#include "../core/compensated_sum.hpp"
#include "../dispersity/concepts.hpp"

namespace jampack {

/// Volume (area in 2D) of a sphere (disk) of diameter D.
template <int Dim, class S>
constexpr S sphere_volume(S diameter) noexcept {
  const S pi = jampack::pi<S>();
  if constexpr (Dim == 3) return pi / S(6) * diameter * diameter * diameter;
  else return pi / S(4) * diameter * diameter;
}

/// Sum of particle volumes of N particles (compensated). Throws invalid_input where the sizes
/// do not describe N particles (a polydisperse list shorter than N was a read past its end).
template <int Dim, Dispersity Sizes>
typename Sizes::scalar_type particle_volume(const Sizes& sizes, index_type n) {
  using S = typename Sizes::scalar_type;
  sizes.check(n);
  neumaier_sum<S> v;
  for (index_type i = 0; i < n; ++i) v.add(sphere_volume<Dim, S>(sizes.diameter(i)));
  return v.value();
}

template <int Dim, Dispersity Sizes>
typename Sizes::scalar_type packing_fraction(const Sizes& sizes, index_type n,
                                             typename Sizes::scalar_type volume) {
  return particle_volume<Dim>(sizes, n) / volume;
}

/// Packing fraction of a scene holding x.
template <class Scene>
typename Scene::scalar_type packing_fraction(const Scene& s, const typename Scene::positions_type& x) {
  return packing_fraction<Scene::dim>(s.dispersity(), particle_count(x), s.box().volume());
}

}  // namespace jampack
