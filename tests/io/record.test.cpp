// two_class_sizes_of, the record's sizes in the packed kernel's two-class form, against
// sizes_of (per-particle diameters, the generic layout) as the oracle:
// - one distinct diameter (mono) and two (BD, the large one first or not, or two diameters one
//   ulp apart) give two classes whose diameters and pair diameters D_ij equal sizes_of's bit for
//   bit over every pair, the smaller diameter in class 0; in double and long double;
// - three distinct diameters (PD), or none (an empty record), give no two-class form.

#include <doctest/doctest.h>

#include "support/records.hpp"

#include <cmath>
#include <vector>
#include "support/scalars.hpp"

using namespace jt;

namespace {

template <class S>
configuration_record<S> record_with_diameters(std::vector<S> d) {
  configuration_record<S> r;
  r.dim = 3;
  r.diameters = std::move(d);
  r.coords.assign(3 * r.diameters.size(), S(0));
  r.types = species_of(r.diameters, &r.sizes_label);
  return r;
}

template <class S>
void check_same_sizes(const configuration_record<S>& r) {
  const auto two = two_class_sizes_of(r);
  REQUIRE(two.has_value());
  const auto per_particle = sizes_of(r);
  const index_type n = r.size();
  bool diameters = true, pairs = true, classes = true;
  for (index_type i = 0; i < n; ++i) {
    diameters = diameters && same_bits(two->diameter(i), per_particle.diameter(i));
    classes = classes && two->type(i) == (r.diameters[std::size_t(i)] == two->min_diameter() ? 0 : 1);
    for (index_type j = 0; j < n; ++j) pairs = pairs && same_bits(two->pair_diameter(i, j), per_particle.pair_diameter(i, j));
  }
  CHECK(diameters);
  CHECK(pairs);
  CHECK(classes);
  CHECK(same_bits(two->small_diameter(), per_particle.min_diameter()));
  CHECK(same_bits(two->large_diameter(), per_particle.max_diameter()));
}

}  // namespace

TEST_CASE_TEMPLATE("two_class_sizes_of gives sizes_of's diameters and pair diameters bit for bit, for 1 or 2 diameters", S,
                   JT_EVERY_SCALAR) {
  SUBCASE("one diameter") { check_same_sizes(record_with_diameters<S>(std::vector<S>(20, S(1) / S(3)))); }
  SUBCASE("BD written by jampack, 2D and 3D") {
    check_same_sizes(hard_record<3, S>(record_sizes::bd, 40, S(0.3), 7));
    check_same_sizes(hard_record<2, S>(record_sizes::bd, 40, S(0), 8));
  }
  SUBCASE("two diameters, the large one first, with every bit used") {
    const S a = S(1.4) + std::numeric_limits<S>::epsilon(), b = S(1) / S(3);
    std::vector<S> d;
    for (int i = 0; i < 30; ++i) d.push_back(i % 3 ? b : a);
    check_same_sizes(record_with_diameters(d));
  }
  SUBCASE("two diameters one ulp apart are two classes") {
    const S a = S(1), b = jt::nextafter(S(1), S(2));
    const auto r = record_with_diameters<S>({b, a, a, b, a});
    check_same_sizes(r);
    CHECK(two_class_sizes_of(r)->small_diameter() < two_class_sizes_of(r)->large_diameter());
  }
}

TEST_CASE_TEMPLATE("two_class_sizes_of gives nothing for three distinct diameters or an empty record", S, JT_EVERY_SCALAR) {
  CHECK_FALSE(two_class_sizes_of(hard_record<3, S>(record_sizes::pd, 40, S(0), 9)).has_value());
  CHECK_FALSE(two_class_sizes_of(record_with_diameters<S>({S(1), S(1.4), S(1), jt::nextafter(S(1.4), S(2))})).has_value());
  CHECK_FALSE(two_class_sizes_of(record_with_diameters<S>({})).has_value());
}
