// What a scene refuses to simulate, and how it says so: N < 2, sizes for another N, non-finite
// coordinates (scene::check), and a box narrower than twice the interaction range plus the skin
// at some strain (checked by scene::check and before every evaluation), each as
// jampack::invalid_input naming the value. The width limit is the one the minimum image needs:
// just above it every evaluation is exact, just below it is refused.

#include <doctest/doctest.h>

#include "support/cases.hpp"

#include <cmath>
#include <limits>
#include "support/scalars.hpp"

using namespace jt;

TEST_CASE_TEMPLATE("scene::check rejects N < 2, sizes for another N and non-finite coordinates, naming the value", S,
                   JT_SCALARS) {
  scene s(harmonic<S>{}, bidisperse<S>(20), lees_edwards_box<3, S>::cube(S(1000), S(0.2)), verlet_list<3, S>(S(0.2)));
  positions_t<3, S> x = random_positions(s.box(), 20, 1);
  CHECK_NOTHROW(s.check(x));
  CHECK_THROWS_WITH_AS(s.check(random_positions(s.box(), 21, 1)),
                       doctest::Contains("hold 20 particles but the configuration has 21"), invalid_input);
  scene one(harmonic<S>{}, monodisperse<S>{}, periodic_box<2, S>::cube(S(100)), all_pairs{});
  CHECK_THROWS_WITH_AS(one.check(random_positions(one.box(), 1, 1)), doctest::Contains("particle count is 1"),
                       invalid_input);
  for (S bad : {std::numeric_limits<S>::quiet_NaN(), std::numeric_limits<S>::infinity(),
                -std::numeric_limits<S>::infinity()}) {
    positions_t<3, S> y = x;
    y(1, 13) = bad;
    CAPTURE(bad);
    CHECK_THROWS_WITH_AS(s.check(y), doctest::Contains("coordinate 1 of particle 13 is"), invalid_input);
  }
  positions_t<3, S> y = x;
  y(2, 4) = std::numeric_limits<S>::infinity();
  CHECK_THROWS_WITH_AS(s.check(y), doctest::Contains("coordinate 2 of particle 4 is inf"), invalid_input);
  y(2, 4) = std::numeric_limits<S>::quiet_NaN();
  CHECK_THROWS_WITH_AS(s.check(y), doctest::Contains("coordinate 2 of particle 4 is nan"), invalid_input);
}

namespace {

// BD (largest contact distance 1.4) in a cube of side l with a Verlet skin: the scene needs
// min_width() > 2 (1.4 + skin) at every strain; for the sheared cube min_width() = l / sqrt(5/4).
template <int Dim, class S, class Box>
void check_width_limit(S skin, S limit_length) {
  using std::pow;
  const index_type n = 12;
  for (S l : {limit_length * (1 - S(1e-9)), limit_length * (1 + S(1e-9))}) {
    const bool too_small = l < limit_length;
    CAPTURE(l);
    scene s(harmonic<S>{}, bidisperse<S>(n), Box::cube(pow(l, S(Dim))), verlet_list<Dim, S>(skin));
    const auto x = random_positions(s.box(), n, 2);
    if (too_small) {
      CHECK_THROWS_WITH_AS(s.check(x), doctest::Contains("box width"), invalid_input);
      CHECK_THROWS_WITH_AS(s.energy(x), doctest::Contains("not larger than 2 x (interaction range + skin)"),
                           invalid_input);
      CHECK_THROWS_AS(s.for_each_interacting_pair(x, [](auto...) {}), invalid_input);
    } else {
      CHECK_NOTHROW(s.check(x));
      CHECK_NOTHROW(s.energy(x));
    }
  }
}

}  // namespace

TEST_CASE_TEMPLATE("a box narrower than twice the interaction range plus skin throws invalid_input", S, JT_SCALARS) {
  using std::sqrt;
  const S reach = S(1.4) + S(0.3);  // bidisperse<S> large diameter, as the scene sees it
  // periodic: the width is the side; sheared: the narrowest width over all tilts, l / sqrt(5/4)
  check_width_limit<3, S, periodic_box<3, S>>(S(0.3), 2 * reach);
  check_width_limit<2, S, periodic_box<2, S>>(S(0.3), 2 * reach);
  check_width_limit<3, S, lees_edwards_box<3, S>>(S(0.3), 2 * reach * sqrt(S(5) / S(4)));
  check_width_limit<2, S, lees_edwards_box<2, S>>(S(0.3), 2 * reach * sqrt(S(5) / S(4)));
  // the message names the width and the reach
  scene s(harmonic<S>{}, bidisperse<S>(4), periodic_box<3, S>(vector_t<3, S>::Constant(3)), verlet_list<3, S>(S(0.3)));
  CHECK_THROWS_WITH_AS(s.check(random_positions(s.box(), 4, 1)), doctest::Contains("box width 3 is not larger"),
                       invalid_input);
  // a compression that takes the box below the limit is refused at the next evaluation
  scene t(harmonic<S>{}, bidisperse<S>(4), periodic_box<3, S>::cube(S(64)), all_pairs{});
  auto x = random_positions(t.box(), 4, 1);
  CHECK_NOTHROW(t.energy(x));
  affine_scale(t.box(), x, S(0.6));  // side 2.4 < 2 x 1.4
  CHECK_THROWS_AS(t.energy(x), invalid_input);
}
