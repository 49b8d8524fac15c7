#pragma once
/// \file
/// A random start as a configuration record, every choice made at run time: dimension, size
/// distribution by name (dispersity/by_name.hpp), N, phi and seed. The record feeds any scene
/// (scene/from_record.hpp) and any writer (io/file.hpp).

#include <cstdint>
#include <string>

#include "../boundary/lees_edwards_box.hpp"
#include "../core/error.hpp"
#include "../dispersity/by_name.hpp"
#include "../io/record.hpp"
#include "random.hpp"

namespace jampack {

/// N particles of the named distribution at packing fraction phi, uniform in a cubic (square)
/// Lees-Edwards box at zero strain. Throws invalid_input naming a bad value.
template <class S>
[[nodiscard]] configuration_record<S> random_record(int dim, const std::string& sizes, index_type n, S phi,
                                                    std::uint64_t seed) {
  using std::isfinite;
  if (n < 2) detail::throw_invalid("particle count is ", n, "; a packing needs N >= 2");
  if (!(phi > 0 && phi < 1) || !isfinite(phi)) detail::throw_invalid("packing fraction is ", phi, "; it must lie in (0, 1)");
  if (dim != 2 && dim != 3) detail::throw_invalid("dimension is ", dim, "; choose 2 or 3");
  return with_sizes_named<S>(sizes, n, seed, [&](auto sz) {
    auto make = [&]<int Dim>() {
      auto p = random_packing<lees_edwards_box<Dim, S>>(sz, n, phi, seed);
      return make_record(p.box, p.sizes, p.x);
    };
    return dim == 2 ? make.template operator()<2>() : make.template operator()<3>();
  });
}

}  // namespace jampack
