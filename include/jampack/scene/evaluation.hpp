#pragma once
/// \file
/// What one evaluation of a scene is asked for and what it returns.

#include <cstddef>

#include "../core/config.hpp"
#include "../core/vector.hpp"

namespace jampack {

/// What one evaluation computes; combine with |. Unrequested work is compiled out.
enum want : unsigned { want_energy = 1u, want_forces = 2u, want_virial = 4u, want_all = 7u };

/// The result of one evaluation. `virial` is W = sum_{i<j} f_ij (outer) r_ij with r_ij = r_i - r_j
/// and f_ij the force on i from j; the paper's stress is sigma = -W / V and the pressure
/// P = tr(W) / (d V), positive for a compressed packing.
template <int Dim, class S>
struct evaluation {
  S energy{0};
  matrix_t<Dim, S> virial = matrix_t<Dim, S>::Zero();
  index_type contacts{0};  ///< pairs in contact: r < contact_distance(potential, D_ij), D_ij for contact potentials
};

namespace detail {
/// Fills the symmetric virial from its upper triangle stored row by row at sums[1], sums[2], ...
/// (sums[0] is the energy), the layout of both the generic loop and the packed kernel.
template <int Dim, class S, class Sums>
void unpack_virial(const Sums& sums, matrix_t<Dim, S>& virial) {
  int c = 1;
  for (int a = 0; a < Dim; ++a)
    for (int b = a; b < Dim; ++b) virial(a, b) = virial(b, a) = sums[static_cast<std::size_t>(c++)];
}
}  // namespace detail

}  // namespace jampack
