#pragma once
/// \file
/// The Hessian of a scene's energy, d2U/dx dx (sparse, Eigen), and the mixed derivative Xi =
/// d2U/dgamma dx and d2U/dgamma2 of an affine simple shear: what linear response needs
/// (observables/linear_response.hpp).
///
/// For a pair at separation d = r_i - r_j (minimum image), r = |d|, n = d / r, the block
///   K = V''(r) n n^T + (V'(r) / r) (I - n n^T)
/// enters H_ii and H_jj with +, H_ij and H_ji with -. The second term is the pre-stress: V' < 0
/// for a repulsion, so it lowers the tangential stiffness. Simple shear maps d -> d + gamma d_g
/// e_x (g the gradient axis), so dd/dgamma = d_g e_x, and
///   Xi_i = sum_j K (d_g e_x)  (with - for j),   d2U/dgamma2 = sum_pairs d_g^2 K_xx,
/// as d is linear in gamma (its second derivative is zero).
/// Flat index of coordinate k of particle i: Dim i + k, the layout of the positions matrix.

#include <Eigen/Sparse>

#include <vector>

#include "../boundary/concepts.hpp"
#include "../core/compensated_sum.hpp"
#include "../core/vector.hpp"
#include "../potential/concepts.hpp"

namespace jampack {

/// Second derivatives of U at a configuration: `h` (Dim N x Dim N, symmetric), `xi`
/// (d2U/dgamma dx, Dim N) and `d2u_dgamma2` (affine, at fixed reference positions).
template <class S>
struct energy_hessian {
  Eigen::SparseMatrix<S> h;
  flat_vector_t<S> xi;
  S d2u_dgamma2 = 0;
  index_type pairs = 0;  ///< interacting pairs that entered
};

namespace detail {

/// The pair block K = V'' n n^T + (V'/r)(I - n n^T) and its action on the shear direction.
template <int Dim, class S>
matrix_t<Dim, S> pair_stiffness_block(const vector_t<Dim, S>& d, S r, S v2, S v1_over_r) {
  const vector_t<Dim, S> n = d / r;
  return (v2 - v1_over_r) * (n * n.transpose()) + v1_over_r * matrix_t<Dim, S>::Identity();
}

}  // namespace detail

/// Hessian and shear derivatives of the scene's energy at x. Pairs with a particle that `skip`
/// marks (rattlers, say) are left out, so those particles' rows are zero. The potential must
/// state its curvature (`stiffness`, V''); V'/r comes from its `evaluate`.
template <class Scene>
  requires PairPotentialWithCurvature<typename Scene::potential_type> && ShearableBoundary<typename Scene::boundary_type>
energy_hessian<typename Scene::scalar_type> hessian(Scene& scene, const typename Scene::positions_type& x,
                                                    const std::vector<bool>& skip = {}) {
  using S = typename Scene::scalar_type;
  constexpr int dim = Scene::dim;
  const index_type n = particle_count(x);
  energy_hessian<S> out;
  out.xi = flat_vector_t<S>::Zero(dim * n);
  std::vector<Eigen::Triplet<S>> t;
  neumaier_sum<S> d2u;
  const auto skipped = [&](index_type i) { return !skip.empty() && skip[static_cast<std::size_t>(i)]; };
  scene.for_each_interacting_pair(x, [&](index_type i, index_type j, const vector_t<dim, S>& d, S r2, S dij) {
    if (skipped(i) || skipped(j)) return;
    using std::sqrt;
    const S r = sqrt(r2);
    const S v1_over_r = -scene.potential().evaluate(r, dij).force_over_r;
    const S v2 = scene.potential().stiffness(r, dij);
    const matrix_t<dim, S> k = detail::pair_stiffness_block<dim, S>(d, r, v2, v1_over_r);
    for (int a = 0; a < dim; ++a)
      for (int b = 0; b < dim; ++b) {
        t.emplace_back(dim * i + a, dim * i + b, k(a, b));
        t.emplace_back(dim * j + a, dim * j + b, k(a, b));
        t.emplace_back(dim * i + a, dim * j + b, -k(a, b));
        t.emplace_back(dim * j + a, dim * i + b, -k(a, b));
      }
    const S dg = d[dim - 1];
    const vector_t<dim, S> kx = k.col(0) * dg;  // K (d_g e_x)
    out.xi.template segment<dim>(dim * i) += kx;
    out.xi.template segment<dim>(dim * j) -= kx;
    d2u.add(dg * kx[0]);  // (d_g e_x)^T K (d_g e_x): d is linear in gamma
    ++out.pairs;
  });
  out.h.resize(dim * n, dim * n);
  out.h.setFromTriplets(t.begin(), t.end());
  out.d2u_dgamma2 = d2u.value();
  return out;
}

}  // namespace jampack
