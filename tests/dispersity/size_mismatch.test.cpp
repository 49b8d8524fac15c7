// A size list for another N is bad input, refused with invalid_input naming both counts at every
// entry that takes sizes and positions together, never an out-of-bounds read: a polydisperse
// list of 400 diameters with 500 positions was a heap-buffer-overflow (AddressSanitizer) in
// polydisperse::diameter through make_record. Regression of issue 15.

#include <doctest/doctest.h>

#include <jampack/jampack.hpp>

#include <vector>
#include "support/scalars.hpp"

using namespace jampack;

TEST_CASE_TEMPLATE("a polydisperse list of 400 diameters with 500 positions is invalid_input at every entry", S, JT_SCALARS) {
  const auto sizes = paper_polydisperse<S>(400, 7);
  const lees_edwards_box<3, S> box(vector_t<3, S>::Constant(S(12)));
  const positions_t<3, S> x = positions_t<3, S>::Random(3, 500) * S(6) + positions_t<3, S>::Constant(3, 500, S(6));
  const auto names_both = doctest::Contains("polydisperse sizes hold 400 diameters but the configuration has 500");
  CHECK_THROWS_WITH_AS(sizes.check(500), names_both, invalid_input);
  CHECK_NOTHROW(sizes.check(400));
  CHECK_THROWS_WITH_AS(make_record(box, sizes, x), names_both, invalid_input);
  CHECK_THROWS_WITH_AS((box_for_packing_fraction<lees_edwards_box<3, S>>(sizes, 500, S(0.5))), names_both, invalid_input);
  CHECK_THROWS_WITH_AS((random_packing<lees_edwards_box<3, S>>(sizes, 500, S(0.5), 3)), names_both, invalid_input);
  CHECK_THROWS_WITH_AS((packing_fraction<3>(sizes, 500, S(1728))), names_both, invalid_input);  // read past the list before
  CHECK(double(packing_fraction<3>(sizes, 400, S(1728))) > 0);
  const scene s(harmonic<S>{}, sizes, box, all_pairs{});
  CHECK_THROWS_WITH_AS(s.check(x), names_both, invalid_input);
  // and the other way round: more diameters than positions
  const positions_t<3, S> fewer = x.leftCols(300);
  CHECK_THROWS_WITH_AS(make_record(box, sizes, fewer),
                       doctest::Contains("polydisperse sizes hold 400 diameters but the configuration has 300"), invalid_input);
}

TEST_CASE_TEMPLATE("a bidisperse type list for another N is invalid_input when a record is made", S, JT_SCALARS) {
  const bidisperse<S> sizes(10);
  const lees_edwards_box<2, S> box(vector_t<2, S>::Constant(S(8)));
  const positions_t<2, S> x = positions_t<2, S>::Zero(2, 12);
  CHECK_THROWS_WITH_AS(make_record(box, sizes, x), doctest::Contains("bidisperse sizes hold 10 particles but the configuration has 12"),
                       invalid_input);
}
