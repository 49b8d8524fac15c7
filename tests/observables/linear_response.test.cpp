// The Hessian and linear response of a packing (observables/hessian.hpp, linear_response.hpp):
// - H is minus the central difference of the forces, column by column, for harmonic, Hertzian
//   and power-law pairs in 2D and 3D at a strain where the tilt is not zero; Xi is minus the
//   central difference of the forces under an affine shear, d2U/dgamma2 the second difference
//   of the energy under it; H is symmetric and annihilates a translation;
// - the lowest eigenvalues from Spectra are those of a dense eigensolver;
// - a relaxed jammed packing has no floppy mode: its zero modes are d translations and d per
//   rattler, and the pinned non-rattler Hessian is positive definite;
// - G from linear response equals the slope of sigma_xz over tiny AQS steps either side of the
//   relaxed start (a symmetric fit, so the quadratic term of sigma(gamma) cancels), in each
//   scalar to what its relaxation resolves (1e-5 relative in double, 1e-8 in long double; the
//   N = 2000 packing reaches 1.7e-7 and 5.6e-10, docs/stability.md).

#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <jampack/observables/linear_response.hpp>

#include "support/cases.hpp"
#include "support/packings.hpp"
#include "support/scalars.hpp"

#include <vector>

using namespace jt;

namespace {

template <class S, int Dim, class Pot>
auto overlapping_scene(index_type n, std::uint64_t seed, Pot pot) {
  auto p = random_packing<lees_edwards_box<Dim, S>>(bidisperse<S>(n), n, S(Dim == 3 ? 0.75 : 0.9), seed);
  p.box.set_strain(S(0.3));
  scene s(pot, std::move(p.sizes), std::move(p.box), verlet_list<Dim, S>(S(0.1)));
  return std::pair{std::move(s), std::move(p.x)};
}

template <class S, int Dim, class Pot>
void check_hessian_against_forces(Pot pot) {
  auto [s, x] = overlapping_scene<S, Dim>(Dim == 3 ? 48 : 12, 3, pot);
  const auto h = hessian(s, x);
  const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> dense = h.h;
  const S step = fd_step<S>();
  const S tol = S(1e4) * step * step;  // O(h^2) truncation, forces of order 0.1
  CHECK(h.pairs > 0);
  // symmetric to round-off (the pair blocks are summed in different orders)
  CHECK((dense - dense.transpose()).cwiseAbs().maxCoeff() <= S(64) * std::numeric_limits<S>::epsilon() * dense.cwiseAbs().maxCoeff());
  for (Eigen::Index q = 0; q < x.size(); ++q) {
    auto xp = x, xm = x;
    xp.data()[q] += step;
    xm.data()[q] -= step;
    positions_t<Dim, S> fp, fm;
    s.energy_and_forces(xp, fp);
    s.energy_and_forces(xm, fm);
    const flat_vector_t<S> column = -(Eigen::Map<const flat_vector_t<S>>(fp.data(), fp.size()) -
                                      Eigen::Map<const flat_vector_t<S>>(fm.data(), fm.size())) / (2 * step);
    CHECK((dense.col(q) - column).cwiseAbs().maxCoeff() < tol);
  }
  // Xi = -dF/dgamma, and d2U/dgamma2 = V d(sigma_xz)/dgamma (the virial route), under the affine shear
  auto sheared = [&](S g, positions_t<Dim, S>& fg) {
    auto t = s;
    auto xg = x;
    affine_shear(t.box(), xg, g);
    return shear_stress(t.evaluate(xg, fg), t.box().volume());
  };
  positions_t<Dim, S> fp, fm;
  const S sp = sheared(step, fp), sm = sheared(-step, fm);
  const flat_vector_t<S> xi_fd = -(Eigen::Map<const flat_vector_t<S>>(fp.data(), fp.size()) -
                                   Eigen::Map<const flat_vector_t<S>>(fm.data(), fm.size())) / (2 * step);
  CHECK((h.xi - xi_fd).cwiseAbs().maxCoeff() < tol);
  CHECK(jt::fabs(s.box().volume() * (sp - sm) / (2 * step) - h.d2u_dgamma2) < tol);
  // a uniform translation is a zero mode
  const flat_vector_t<S> shift = flat_vector_t<S>::Ones(x.size());
  CHECK((h.h * shift).cwiseAbs().maxCoeff() < S(100) * std::numeric_limits<S>::epsilon());
}


}  // namespace

TEST_CASE_TEMPLATE("the Hessian is minus the central difference of the forces; Xi and d2U/dgamma2 those of the shear", S,
                   JT_SCALARS) {
  check_hessian_against_forces<S, 2>(harmonic<S>{});
  check_hessian_against_forces<S, 3>(harmonic<S>{});
  check_hessian_against_forces<S, 3>(hertzian<S>{});
  check_hessian_against_forces<S, 2>(power_law<S>{S(1), S(3.5)});
}

TEST_CASE("Spectra's lowest eigenvalues of the pinned Hessian are a dense eigensolver's") {
  auto p = relaxed_packing<double>(64, 4);
  const auto r = pinned_hessian(p.scene, p.x);
  const std::vector<double> low = lowest_eigenvalues(r.h, 5);
  REQUIRE(low.size() == 5);
  const Eigen::MatrixXd dense = r.h;
  const Eigen::VectorXd all = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(dense).eigenvalues();
  for (int k = 0; k < 5; ++k) CHECK(low[static_cast<std::size_t>(k)] == doctest::Approx(all[k]).epsilon(1e-9));
  CHECK(all[0] > 0);
}

// not quad (here and below): relaxing N = 128 to quad's tolerance and its AQS steps take 25-60 s
TEST_CASE_TEMPLATE("a relaxed jammed packing has d translations and d zero modes per rattler, no floppy mode", S,
                   JT_SCALARS_NOT_QUAD) {
  auto p = relaxed_packing<S>(128, 5);
  const auto c = measure(p.scene, p.x).contacts;
  const zero_mode_count z = zero_modes(p.scene, p.x);
  REQUIRE(z.converged);
  CHECK(z.floppy == 0);
  CHECK(z.total == 3 * (1 + c.rattlers));
  CHECK(z.lowest > z.threshold);
}

TEST_CASE_TEMPLATE("G from linear response is the slope of sigma_xz over tiny AQS steps on the elastic branch", S,
                   JT_SCALARS_NOT_QUAD) {
  auto p = relaxed_packing<S>(128, 5);
  const auto lr = shear_modulus(p.scene, p.x);
  REQUIRE(lr.solved);
  CHECK(lr.g > 0);
  CHECK(lr.relaxation > 0);  // non-affine relaxation lowers the modulus
  CHECK(lr.residual < S(1e3) * std::numeric_limits<S>::epsilon());
  // sigma_xz at gamma = -2h .. 2h, each an AQS step from the relaxed start
  const S h = S(1e-7);
  conjugate_gradient cg;
  std::vector<S> gamma, sigma;
  for (int k = -2; k <= 2; ++k) {
    auto q = p;
    const auto rec = aqs_step(q.scene, q.x, cg, max_force_below{force_tolerance<S>()}, S(k) * h);
    REQUIRE(rec.relaxation.converged());
    gamma.push_back(rec.gamma);
    sigma.push_back(rec.observed.shear_stress);
  }
  const S slope = fit_line(gamma, sigma).slope;
  CAPTURE(lr.g);
  CAPTURE(slope);
  // the slope resolves sigma to the residual forces: ~tol / h relative in double
  const S agree = std::is_same_v<S, double> ? S(1e-5) : S(1e-8);
  CHECK(relative(lr.g, slope) < agree);
}
