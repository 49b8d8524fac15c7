// A minimizer continued by a second rule where it stalls (minimize/fallback.hpp): CG whose line
// search is crippled (one trial per line, so it stalls at once on a jammed packing) is carried to
// the tolerance by FIRE, and the result says so (fallbacks = 1, iterations and evaluations of
// both runs); a CG that converges by itself is untouched, bit for bit, with fallbacks = 0; the
// protocols add the fallbacks of their minimizations.

#include <doctest/doctest.h>

#include "support/packings.hpp"

#include <cstring>
#include <string>
#include <vector>

using namespace jt;

TEST_CASE("a stalled CG continued by FIRE converges and reports one fallback") {
  auto p = random_bd_packing<double>(128, 0.80, 11);
  cg_parameters crippled;
  crippled.max_line_evaluations = 1;
  {
    auto q = p;
    const auto alone = relax(q.scene, q.x, conjugate_gradient(crippled), max_force_below{1e-13});
    REQUIRE(alone.relaxation.status == minimize_status::stalled);  // the case the fallback is for
    CHECK(alone.relaxation.fallbacks == 0);
  }
  std::vector<long> starts, lasts;  // per run seen by the observer: first and last iteration
  auto count = [&](const minimize_progress<double>& m) {
    if (m.iteration == 0) starts.push_back(m.iteration), lasts.push_back(0);
    else lasts.back() = m.iteration;
  };
  const auto r = relax(p.scene, p.x, with_progress(with_fallback(conjugate_gradient(crippled), fire()), count),
                       max_force_below{1e-13});
  CHECK(r.relaxation.status == minimize_status::converged);
  CHECK(r.relaxation.max_force <= 1e-13);
  CHECK(r.relaxation.fallbacks == 1);
  REQUIRE(starts.size() == 2);  // CG, then FIRE from where it stopped
  CHECK(r.relaxation.iterations == lasts[0] + lasts[1]);
  CHECK(std::string(decltype(with_fallback(conjugate_gradient(), fire()))::name()) == "cg");
}

TEST_CASE("a CG that converges by itself is untouched by its fallback") {
  const auto start = random_bd_packing<double>(128, 0.80, 12);
  auto a = start, b = start;
  const auto bare = relax(a.scene, a.x, conjugate_gradient(), max_force_below{1e-13});
  const auto guarded = relax(b.scene, b.x, with_fallback(conjugate_gradient(), fire()), max_force_below{1e-13});
  REQUIRE(bare.relaxation.converged());
  CHECK(guarded.relaxation.fallbacks == 0);
  CHECK(guarded.relaxation.iterations == bare.relaxation.iterations);
  CHECK(guarded.relaxation.force_evaluations == bare.relaxation.force_evaluations);
  CHECK(std::memcmp(a.x.data(), b.x.data(), sizeof(double) * std::size_t(a.x.size())) == 0);
}

TEST_CASE("AQS counts the steps whose minimization fell back") {
  auto p = random_bd_packing<double>(128, 0.80, 13);
  cg_parameters crippled;
  crippled.max_line_evaluations = 1;
  const auto m = with_fallback(conjugate_gradient(crippled), fire());
  REQUIRE(relax(p.scene, p.x, m, max_force_below{1e-13}).relaxation.converged());
  const auto out = aqs_shear(p.scene, p.x, m, max_force_below{1e-13}, aqs_parameters{.dgamma = 1e-3, .gamma_max = 3e-3});
  CHECK(out.status == minimize_status::converged);
  CHECK(out.steps == 3);
  CHECK(out.fallbacks >= 1);
  CHECK(out.fallbacks <= out.steps);
}
