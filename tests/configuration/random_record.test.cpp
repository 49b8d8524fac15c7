// random_record: a random start chosen at run time, checked against independent computations:
// - "mono", "bd" and "pd" give N particles with 1, 2 and N distinct diameters (the BD pair
//   1 : 1.4), labelled so, in 2D and 3D, every coordinate inside the box;
// - the packing fraction of the record, sum of sphere volumes over the box volume computed here
//   in long double, is the phi asked for to rounding (double and long double records);
// - the same seed gives the same record bit for bit, another seed other positions;
// - a bad distribution name, N < 2, phi outside (0, 1) or non-finite, and a dimension other than
//   2 or 3 are refused with invalid_input naming the value.

#include <doctest/doctest.h>

#include "support/records.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <string>
#include "support/scalars.hpp"

using namespace jt;

namespace {

template <class S>
long double record_packing_fraction(const configuration_record<S>& r) {
  long double v = 0;
  for (S d : r.diameters) {
    const auto dd = static_cast<long double>(d);
    v += r.dim == 3 ? std::numbers::pi_v<long double> / 6 * dd * dd * dd : std::numbers::pi_v<long double> / 4 * dd * dd;
  }
  long double box = 1;
  for (int k = 0; k < r.dim; ++k) box *= static_cast<long double>(r.lengths[std::size_t(k)]);
  return v / box;
}

template <class S>
void check_record(int dim, const std::string& name, S phi) {
  CAPTURE(dim);
  CAPTURE(name);
  const index_type n = 50;
  const auto r = random_record<S>(dim, name, n, phi, 11);
  REQUIRE(r.size() == n);
  CHECK(r.dim == dim);
  CHECK(r.coords.size() == std::size_t(dim * n));
  CHECK(r.sizes_label == name);
  const std::set<S> distinct(r.diameters.begin(), r.diameters.end());
  if (name == "mono") CHECK(distinct.size() == 1);
  if (name == "bd") {
    REQUIRE(distinct.size() == 2);
    CHECK(*distinct.rbegin() / *distinct.begin() == doctest::Approx(1.4).epsilon(1e-15));
  }
  if (name == "pd") CHECK(distinct.size() == std::size_t(n));
  const long double got = record_packing_fraction(r);  // the oracle is long double: its epsilon bounds quad's check
  const long double eps = std::max((long double)std::numeric_limits<S>::epsilon(), std::numeric_limits<long double>::epsilon());
  CHECK(jt::fabs(got / (long double)phi - 1) < 16 * eps);
  bool inside = true;
  for (index_type i = 0; i < n; ++i)
    for (int k = 0; k < dim; ++k) {
      const S c = r.coords[std::size_t(dim * i + k)];
      inside = inside && c >= 0 && c <= r.lengths[std::size_t(k)];
    }
  CHECK(inside);
}

}  // namespace

TEST_CASE_TEMPLATE("random_record: mono, bd and pd records of N particles at the asked phi, in 2D and 3D", S, JT_SCALARS) {
  for (int dim : {2, 3})
    for (const char* name : {"mono", "bd", "pd"}) {
      check_record<S>(dim, name, S(0.3));
      check_record<S>(dim, name, S(0.1) / S(3));
    }
}

TEST_CASE("random_record: the same seed gives the same record bit for bit, another seed other positions") {
  const auto a = random_record<double>(3, "pd", 40, 0.5, 7), b = random_record<double>(3, "pd", 40, 0.5, 7);
  const auto c = random_record<double>(3, "pd", 40, 0.5, 8);
  check_same_record(a, b);
  CHECK(a.coords != c.coords);
  CHECK(same_bits(a.diameters, b.diameters));
}

TEST_CASE("random_record refuses a bad name, N, phi or dimension with invalid_input naming the value") {
  CHECK_THROWS_WITH_AS((void)random_record<double>(3, "tridisperse", 10, 0.5, 1), doctest::Contains("'tridisperse'"), invalid_input);
  CHECK_THROWS_WITH_AS((void)random_record<double>(3, "bd", 1, 0.5, 1), doctest::Contains("particle count is 1"), invalid_input);
  CHECK_THROWS_WITH_AS((void)random_record<double>(3, "bd", 10, 1.5, 1), doctest::Contains("packing fraction is 1.5"), invalid_input);
  CHECK_THROWS_WITH_AS((void)random_record<double>(3, "bd", 10, 0.0, 1), doctest::Contains("packing fraction is 0"), invalid_input);
  CHECK_THROWS_WITH_AS((void)random_record<double>(3, "bd", 10, std::numeric_limits<double>::quiet_NaN(), 1),
                       doctest::Contains("packing fraction is nan"), invalid_input);
  CHECK_THROWS_WITH_AS((void)random_record<double>(4, "bd", 10, 0.5, 1), doctest::Contains("dimension is 4"), invalid_input);
}
