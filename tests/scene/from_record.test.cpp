// with_record_scene picks the scene of a record by its diameters and the build:
// - a BD (or mono) record gets two_class_record_scene wherever its packed kernel runs (double,
//   harmonic; this file turns the one-lane packed layout on, as packed_kernel.test.cpp does, so
//   the portable build takes that branch too), a PD record record_scene, which runs the packed
//   kernel too (per-particle diameters), and so does a BD record in long double (no packed
//   kernel there); the body sees the scene type (std::is_same);
// - on a BD record, overlapping and sheared, in 2D and 3D, the scene it picks gives the energy,
//   forces and contacts that record_scene built by hand gives, to rounding;
// - the skin and the potential passed in reach the scene.

#define JAMPACK_PACKED_SCALAR 1  // the packed layout even where no SIMD lanes are compiled

#include <doctest/doctest.h>

#include "support/packings.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

using namespace jt;

namespace {

enum class picked { two_class, per_particle };

template <int Dim, class S, class Pot = harmonic<S>>
picked pick(const configuration_record<S>& r) {
  return with_record_scene<Dim, S, Pot>(r, S(0.2), [](auto&& scene) {
    using T = std::remove_cvref_t<decltype(scene)>;
    static_assert(std::is_same_v<T, two_class_record_scene<Dim, S, Pot>> || std::is_same_v<T, record_scene<Dim, S, Pot>>);
    return std::is_same_v<T, two_class_record_scene<Dim, S, Pot>> ? picked::two_class : picked::per_particle;
  });
}

template <int Dim>
void check_same_physics(std::uint64_t seed, double strain) {
  CAPTURE(Dim);
  CAPTURE(strain);
  auto r = random_record<double>(Dim, "bd", 64, 0.8, seed);
  r.strain = strain;
  const auto x = positions_of<Dim>(r);
  record_scene<Dim, double, harmonic<double>> by_hand(harmonic<double>{}, sizes_of(r), box_of<Dim>(r), verlet_list<Dim, double>(0.2));
  positions_t<Dim, double> f_hand;
  const auto e_hand = by_hand.template compute<want_all>(x, &f_hand);
  REQUIRE(e_hand.contacts > 0);
  const auto checked = with_record_scene<Dim, double, harmonic<double>>(r, 0.2, [&](auto&& scene) {
    using T = std::remove_cvref_t<decltype(scene)>;
    CHECK(std::is_same_v<T, two_class_record_scene<Dim, double, harmonic<double>>>);
    // the packed kernel: on the build's widest lanes (avx512 or avx2 under -march=native; one
    // scalar lane otherwise, whose bits are the generic loop's)
    CHECK(std::string(scene.kernel_name()) == jampack::detail::native_lanes::name());
    CHECK(scene.neighbors().skin() == 0.2);
    positions_t<Dim, double> f;
    const auto e = scene.template compute<want_all>(x, &f);
    const double eps = std::numeric_limits<double>::epsilon();
    CHECK(e.contacts == e_hand.contacts);
    CHECK(std::fabs(e.energy - e_hand.energy) <= 64 * eps * std::fabs(e_hand.energy));
    CHECK((f - f_hand).cwiseAbs().maxCoeff() <= 1e3 * eps * (1 + f_hand.cwiseAbs().maxCoeff()));
    return true;
  });
  CHECK(checked);
}

}  // namespace

TEST_CASE("with_record_scene picks two classes for a BD or mono record and per-particle sizes for PD") {
  static_assert(two_class_record_scene<3, double, harmonic<double>>::packed_kernel);
  static_assert(!two_class_record_scene<3, long double, harmonic<long double>>::packed_kernel);
  static_assert(record_scene<3, double, harmonic<double>>::packed_kernel && record_scene<2, double, hertzian<double>>::packed_kernel);
  CHECK(pick<3, double>(random_record<double>(3, "bd", 32, 0.5, 1)) == picked::two_class);
  CHECK(pick<2, double>(random_record<double>(2, "bd", 32, 0.5, 1)) == picked::two_class);
  CHECK(pick<3, double>(random_record<double>(3, "mono", 32, 0.5, 1)) == picked::two_class);
  CHECK(pick<3, double>(random_record<double>(3, "pd", 32, 0.5, 1)) == picked::per_particle);
  CHECK(pick<2, double>(random_record<double>(2, "pd", 32, 0.5, 1)) == picked::per_particle);
  // no packed kernel in long double: per-particle sizes, BD or not
  CHECK(pick<3, long double>(random_record<long double>(3, "bd", 32, 0.5L, 1)) == picked::per_particle);
}

TEST_CASE("the scene with_record_scene picks for a BD record gives record_scene's energy, forces and contacts") {
  check_same_physics<3>(3, 0.0);
  check_same_physics<3>(4, 0.37);
  check_same_physics<2>(5, 0.0);
  check_same_physics<2>(6, -1.3);
}

TEST_CASE("with_record_scene passes the potential on to the scene") {
  const auto r = random_record<double>(3, "pd", 128, 0.8, 2);
  const auto x = positions_of<3>(r);
  const double e2 = with_record_scene<3, double, harmonic<double>>(r, 0.2, [&](auto&& s) { return s.energy(x); },
                                                                   harmonic<double>{2.0});
  const double e1 = with_record_scene<3, double, harmonic<double>>(r, 0.2, [&](auto&& s) { return s.energy(x); });
  REQUIRE(e1 > 0);
  CHECK(e2 == doctest::Approx(2 * e1).epsilon(1e-14));  // U = eps/2 sum delta^2: linear in eps
}
