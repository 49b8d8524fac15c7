// The square-root-free lower bound on the pair collision time that the EDMD's vectorized
// candidate loop computes: never above the exact time (collision_time), equal to it in every
// case that needs no square root, and close to it for head-on approaches.
#include <doctest/doctest.h>

#include <jampack/core/random.hpp>
#include <jampack/hard_sphere/collision.hpp>

#include <cmath>
#include <limits>

using namespace jampack;

TEST_CASE("the collision-time bound never exceeds the exact time and equals it where no root is needed") {
  rng gen(17);
  int approaching = 0, exact_cases = 0, growth_cases = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    const double sigma = 0.7 + 0.8 * gen.uniform();
    const double a = trial % 4 == 0 ? 0.5 * gen.uniform() : 0.0;  // growing contact distance
    // gap c from overlapping by round-off to well apart; b from receding to head-on
    const double r = sigma * (trial % 10 == 0 ? 1 - 1e-14 * gen.uniform() : 1 + 2 * gen.uniform());
    const double v = 2 * gen.uniform();
    const double cos_t = 2 * gen.uniform() - 1;
    const double b = r * v * cos_t, v2 = v * v, c = r * r - sigma * sigma;
    const double exact = collision_time(b, v2, c, sigma, a);
    const double bound = collision_time_lower_bound(b, v2, c, sigma, a);
    REQUIRE(bound <= exact);
    const double A = v2 - a * a, B = b - sigma * a;
    if (c <= 0 || (A > 0 && (B >= 0 || B * B - A * c < 0))) {
      REQUIRE(bound == exact);  // contact, receding or missing: no root taken, no bound needed
      ++exact_cases;
    } else if (A > 0) {
      // tau = C / (-B + sqrt(disc)) >= C / (-2B): tight for a head-on pair (disc ~ B^2)
      ++approaching;
      if (A * c < 1e-6 * B * B) CHECK(bound == doctest::Approx(exact).epsilon(1e-6));
    } else {
      REQUIRE(bound == 0.0);  // growth outruns the pair: no cheap bound
      ++growth_cases;
    }
  }
  CHECK(approaching > 10000);
  CHECK(exact_cases > 10000);
  CHECK(growth_cases > 100);
}
