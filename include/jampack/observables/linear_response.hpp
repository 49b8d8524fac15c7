#pragma once
/// \file
/// Linear response of a mechanically stable packing: the shear modulus
///   G = (1/V) (d2U/dgamma2 - Xi^T H^+ Xi)
/// (the affine Born term minus the relaxation of the non-affine displacements u = H^+ Xi), the
/// zero modes of its Hessian and the bottom of its spectrum. Needs Spectra (libspectra-dev,
/// header-only over Eigen) for the eigenvalues; jampack.hpp does not include this header.
///
/// The Hessian is taken over the non-rattlers only (pairs with a rattler are left out; a rattler
/// carries no load and contributes d zero modes of its own), and one non-rattler is pinned:
/// Xi sums to zero over the particles (every pair adds +K e and -K e), so H u = Xi has solutions
/// unique up to a translation, and fixing the pinned particle's u to 0 picks one without
/// changing Xi^T u. The pinned, reduced Hessian H_r is positive definite exactly when the
/// non-rattler network is rigid: its zero eigenvalues are the zero modes beyond the d
/// translations and d per rattler.

#include <Eigen/SparseCholesky>
#include <Spectra/MatOp/SparseSymShiftSolve.h>
#include <Spectra/SymEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "../core/error.hpp"
#include "contacts.hpp"
#include "hessian.hpp"

namespace jampack {

/// The non-rattler Hessian with one particle pinned: `h` over the reduced coordinates, `xi`
/// restricted to them, and where each particle's coordinates went (-1: rattler or pinned).
template <class S>
struct reduced_hessian {
  Eigen::SparseMatrix<S> h;
  flat_vector_t<S> xi;
  S d2u_dgamma2 = 0;
  index_type rattlers = 0;
  index_type pinned = -1;
  std::vector<index_type> first_coordinate;  ///< per particle: its first reduced index, or -1
};

/// The pinned non-rattler Hessian of the scene at x (see the file comment). Throws
/// invalid_input when every particle is a rattler (no network to respond).
template <class Scene>
reduced_hessian<typename Scene::scalar_type> pinned_hessian(Scene& scene, const typename Scene::positions_type& x) {
  using S = typename Scene::scalar_type;
  constexpr int dim = Scene::dim;
  const index_type n = particle_count(x);
  const contact_statistics c = contact_numbers(scene, x);
  if (c.non_rattlers == 0) detail::throw_invalid("all ", n, " particles are rattlers; there is no contact network to respond");
  const energy_hessian<S> full = hessian(scene, x, c.is_rattler);
  reduced_hessian<S> out;
  out.rattlers = c.rattlers;
  out.d2u_dgamma2 = full.d2u_dgamma2;
  out.first_coordinate.assign(static_cast<std::size_t>(n), -1);
  index_type next = 0;
  for (index_type i = 0; i < n; ++i) {
    if (c.is_rattler[static_cast<std::size_t>(i)]) continue;
    if (out.pinned < 0) {
      out.pinned = i;
      continue;
    }
    out.first_coordinate[static_cast<std::size_t>(i)] = next;
    next += dim;
  }
  // reduced index of flat coordinate q, or -1
  const auto reduced = [&](Eigen::Index q) -> Eigen::Index {
    const index_type f = out.first_coordinate[static_cast<std::size_t>(q / dim)];
    return f < 0 ? -1 : f + q % dim;
  };
  std::vector<Eigen::Triplet<S>> t;
  t.reserve(static_cast<std::size_t>(full.h.nonZeros()));
  for (Eigen::Index col = 0; col < full.h.outerSize(); ++col)
    for (typename Eigen::SparseMatrix<S>::InnerIterator it(full.h, col); it; ++it) {
      const Eigen::Index a = reduced(it.row()), b = reduced(it.col());
      if (a >= 0 && b >= 0) t.emplace_back(static_cast<int>(a), static_cast<int>(b), it.value());
    }
  out.h.resize(next, next);
  out.h.setFromTriplets(t.begin(), t.end());
  out.xi.resize(next);
  for (Eigen::Index q = 0; q < full.xi.size(); ++q)
    if (const Eigen::Index a = reduced(q); a >= 0) out.xi[a] = full.xi[q];
  return out;
}

/// The shear modulus from linear response and its parts, all divided by the volume.
template <class S>
struct shear_response {
  S g = 0;           ///< (1/V) (d2U/dgamma2 - Xi^T H^+ Xi)
  S affine = 0;      ///< (1/V) d2U/dgamma2: the Born term, no relaxation
  S relaxation = 0;  ///< (1/V) Xi^T H^+ Xi >= 0
  S residual = 0;    ///< |H_r u - Xi| / |Xi| of the solve (its accuracy)
  index_type rattlers = 0;
  bool solved = false;  ///< false: H_r is not positive definite (a floppy network); g is then NaN
};

/// G of the packing at x by a sparse LDL^T solve of H_r u = Xi (Eigen's SimplicialLDLT). A
/// packing that is not a rigid minimum gives solved = false and NaN, never a number that looks
/// right.
template <class Scene>
shear_response<typename Scene::scalar_type> shear_modulus(Scene& scene, const typename Scene::positions_type& x) {
  using S = typename Scene::scalar_type;
  const reduced_hessian<S> r = pinned_hessian(scene, x);
  const S volume = scene.box().volume();
  shear_response<S> out;
  out.rattlers = r.rattlers;
  out.affine = r.d2u_dgamma2 / volume;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<S>> ldlt(r.h);
  const bool positive = ldlt.info() == Eigen::Success && (ldlt.vectorD().array() > S(0)).all();
  if (!positive) {
    out.g = out.relaxation = out.residual = std::numeric_limits<S>::quiet_NaN();
    return out;
  }
  const flat_vector_t<S> u = ldlt.solve(r.xi);
  out.solved = true;
  out.relaxation = r.xi.dot(u) / volume;
  out.g = out.affine - out.relaxation;
  const S xi_norm = r.xi.norm();
  out.residual = xi_norm > S(0) ? (r.h * u - r.xi).norm() / xi_norm : S(0);
  return out;
}

/// The k lowest eigenvalues of a symmetric positive semi-definite sparse matrix, ascending, by
/// shift-invert Lanczos (Spectra) about a shift just below zero. Computed in double whatever the
/// matrix's scalar. Fewer than k values (or none) when Spectra did not converge.
template <class S>
std::vector<double> lowest_eigenvalues(const Eigen::SparseMatrix<S>& h, int k) {
  const Eigen::SparseMatrix<double> m = h.template cast<double>();
  const int n = static_cast<int>(m.rows());
  if (k < 1 || n < 2) detail::throw_invalid("asked for ", k, " eigenvalues of a ", n, " x ", n, " matrix");
  k = std::min(k, n - 1);
  // shift below the spectrum by a small fraction of the mean diagonal, so that H - sigma I is
  // positive definite and the eigenvalues nearest the shift are the lowest
  const double scale = n > 0 ? std::max(m.diagonal().cwiseAbs().mean(), 1e-300) : 1.0;
  Spectra::SparseSymShiftSolve<double> op(m);
  Spectra::SymEigsShiftSolver<Spectra::SparseSymShiftSolve<double>> eigs(op, k, std::min(n, std::max(2 * k + 1, 20)),
                                                                          -1e-6 * scale);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12);
  if (eigs.info() != Spectra::CompInfo::Successful) return {};
  const Eigen::VectorXd v = eigs.eigenvalues();
  std::vector<double> out(v.data(), v.data() + v.size());
  std::sort(out.begin(), out.end());
  return out;
}

/// Zero modes of a packing's Hessian: d translations, d per rattler, and `floppy`, the zero
/// eigenvalues of the pinned non-rattler Hessian (0 for a rigid network).
struct zero_mode_count {
  index_type translations = 0;
  index_type rattler_modes = 0;
  index_type floppy = 0;
  index_type total = 0;
  double lowest = 0;     ///< lowest eigenvalue of the pinned non-rattler Hessian
  double threshold = 0;  ///< eigenvalues below this counted as zero
  bool converged = false;
};

/// Counts the zero modes of the packing at x: the `probe` lowest eigenvalues of the pinned
/// non-rattler Hessian are computed, and those below `relative_threshold` times its mean
/// diagonal are floppy modes.
template <class Scene>
zero_mode_count zero_modes(Scene& scene, const typename Scene::positions_type& x, double relative_threshold = 1e-8,
                           int probe = 6) {
  const auto r = pinned_hessian(scene, x);
  zero_mode_count out;
  out.translations = Scene::dim;
  out.rattler_modes = Scene::dim * r.rattlers;
  const std::vector<double> low = lowest_eigenvalues(r.h, probe);
  out.converged = !low.empty();
  out.threshold = relative_threshold * double(r.h.diagonal().cwiseAbs().mean());
  for (double v : low) out.floppy += v < out.threshold ? 1 : 0;
  out.lowest = out.converged ? low.front() : std::numeric_limits<double>::quiet_NaN();
  out.total = out.translations + out.rattler_modes + out.floppy;
  return out;
}

}  // namespace jampack
