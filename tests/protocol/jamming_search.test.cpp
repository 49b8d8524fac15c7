// The jamming-density search of the paper's SI (compress while unjammed, decompress while
// jammed, halving the step at each change; jammed means E/N > 1e-16 after minimization), on
// 3D BD packings:
// - FIRE and CG, started from one unjammed relaxed packing just below its jamming point, report
//   the same phi_J within the bracket (N = 64, double and long double);
// - the packing the search leaves at phi_J is unjammed, and compressed to the bracket's jammed
//   end it is jammed with a mechanically stable contact network (Z_NR near 2d);
// - phi_J of N = 256 lies in [0.63, 0.66] (random close packing of the BD mixture);
// - the search is deterministic: the same start gives the same bits;
// - the extrapolated final decompression steps by the stated fraction of the distance to the
//   phi_J of E = c (phi - phi_J)^alpha, and ends with an unjammed packing at phi_J whose
//   jammed end is jammed, in fewer minimizations than the fixed steps;
// - bad parameters throw invalid_input naming the value; a search with no bracket says so.

#include <doctest/doctest.h>

#include "support/packings.hpp"

#include <cmath>
#include <limits>
#include "support/scalars.hpp"

using namespace jt;

namespace {

/// The starting point shared by the tests of one precision: 64 BD spheres from a random start
/// at phi = 0.60, a coarse FIRE search (step down to 1e-5) with the final cycle (compress in
/// 1e-5 until E/N > 1e-10, decompress in 1e-6 until unjammed). It leaves x relaxed and unjammed
/// at phi_J of its basin, with phi_J + 1e-6 jammed.
template <class S>
struct prepared {
  packing<S> at_phi_j;
  jamming_result<S> search;
};

template <class S>
const prepared<S>& prepared_at_jamming() {
  static const prepared<S> p = [] {
    auto q = random_bd_packing<S>(64, S(0.60), 7);
    fire minimizer;
    const max_force_below conv{force_tolerance<S>()};
    REQUIRE(relax(q.scene, q.x, minimizer, conv).relaxation.converged());
    jamming_parameters jp;
    jp.dphi_min = 1e-5;
    jp.final_compress_energy = 1e-10;
    const auto r = jamming_search(q.scene, q.x, minimizer, conv, jp);
    return prepared<S>{q, r};
  }();
  return p;
}

/// The prepared packing 2e-5 below its phi_J: a start for searches that stay near one basin.
template <class S>
packing<S> below_phi_j(const prepared<S>& prep) {
  auto start = prep.at_phi_j;
  set_packing_fraction(start.scene, start.x, prep.search.phi_j - S(2e-5));
  return start;
}

/// A fine search from there (dphi 5e-6 halving below 5e-7), its final compression up to
/// E/N > final_energy.
inline jamming_parameters fine_search(double final_energy) {
  jamming_parameters jp;
  jp.dphi_start = 5e-6;
  jp.dphi_min = 5e-7;
  jp.final_compress_energy = final_energy;
  return jp;
}

}  // namespace

// not quad: a search is hundreds of minimizations, minutes in software arithmetic
TEST_CASE_TEMPLATE("fire and cg find the same phi_J, within the bracket, from one unjammed start just below jamming", S,
                   JT_SCALARS_NOT_QUAD) {
  const auto& prep = prepared_at_jamming<S>();
  REQUIRE(prep.search.status == jamming_status::converged);
  // Below jamming the minimum of an unjammed packing is degenerate (any E = 0 state will do),
  // so two minimizers compressed from far below reach different E = 0 states and then different
  // jamming points. Started a few 1e-6 below the jamming point of one basin, with compression
  // steps of 1e-6, every relaxation moves the packing by less than the overlaps it removes
  // (~1e-6) and both minimizers follow that basin to its jamming point: the classification
  // jammed / unjammed at each density, i.e. whether each minimizer reaches E = 0 or a jammed
  // minimum with E/N > 1e-16, is what is compared.
  const S phi_j = prep.search.phi_j;
  jamming_parameters jp;
  jp.dphi_start = 1e-6;
  jp.dphi_min = 1.5e-7;
  jp.final_cycle = false;
  const max_force_below conv{force_tolerance<S>()};
  auto run = [&](auto minimizer) {
    auto q = prep.at_phi_j;
    set_packing_fraction(q.scene, q.x, phi_j - S(4e-6));
    return jamming_search(q.scene, q.x, minimizer, conv, jp);
  };
  const auto by_fire = run(fire{});
  const auto by_cg = run(conjugate_gradient{});
  REQUIRE(by_fire.status == jamming_status::converged);
  REQUIRE(by_cg.status == jamming_status::converged);
  CHECK(by_fire.failed_minimizations == 0);
  CHECK(by_cg.failed_minimizations == 0);
  const S width = std::max(by_fire.phi_jammed - by_fire.phi_unjammed, by_cg.phi_jammed - by_cg.phi_unjammed);
  CAPTURE(by_fire.phi_j);
  CAPTURE(by_cg.phi_j);
  CHECK(width > 0);
  CHECK(width < S(3e-7));  // the last step taken: below 2 dphi_min
  using std::abs;
  CHECK(abs(by_fire.phi_j - by_cg.phi_j) <= width);
  // and both on the basin's jamming point found by the coarse search (bracket 1e-6)
  CHECK(by_cg.phi_j >= prep.search.phi_unjammed - S(1e-7));
  CHECK(by_cg.phi_j <= prep.search.phi_jammed + S(1e-7));
}

// not quad: a search is hundreds of minimizations, minutes in software arithmetic
TEST_CASE_TEMPLATE("the packing at phi_J is unjammed and the bracket's jammed end is jammed and mechanically stable", S,
                   JT_SCALARS_NOT_QUAD) {
  const auto& prep = prepared_at_jamming<S>();
  REQUIRE(prep.search.status == jamming_status::converged);
  const S n = 64;
  auto q = prep.at_phi_j;
  // the search leaves x at phi_J
  CHECK(relative(packing_fraction(q.scene, q.x), prep.search.phi_j) < S(1e-14));
  CHECK(prep.search.phi_jammed > prep.search.phi_j);
  CHECK(prep.search.phi_jammed - prep.search.phi_j <= S(1.01e-6));  // the final decompression step
  fire minimizer;
  const max_force_below conv{force_tolerance<S>()};
  const auto at = rapid_quench(q.scene, q.x, minimizer, conv, prep.search.phi_j);
  REQUIRE(at.relaxation.converged());
  CHECK(at.relaxation.value / n <= S(1e-16));
  const auto above = rapid_quench(q.scene, q.x, minimizer, conv, prep.search.phi_jammed);
  REQUIRE(above.relaxation.converged());
  CHECK(above.relaxation.value / n > S(1e-16));
  CHECK(above.observed.pressure > 0);
  // jammed in the mechanical sense too: at least the isostatic count of non-rattler contacts,
  // d (N_nr - 1) + 1 in a periodic box, and not far above it this close to phi_J
  const auto& c = above.observed.contacts;
  CAPTURE(c.z_nr);
  CHECK(c.non_rattlers > n / 2);
  CHECK(c.non_rattler_contacts >= 3 * (c.non_rattlers - 1) + 1);
  CHECK(c.z_nr < 6.5);
}

TEST_CASE("phi_J of a 3D BD packing of 256 spheres lies in [0.63, 0.66]") {
  // Random close packing of the 1 : 1.4 mixture is near 0.64-0.65; small systems and fast
  // compressions spread it over a few 1e-3. The bisection stops at a step of 1e-5 and the final
  // cycle is skipped, which keeps this near 3 s with FIRE in double (the bracket is then under
  // 2e-5 wide, far inside the interval checked).
  auto p = random_bd_packing<double>(256, 0.60, 7);
  fire minimizer;
  const max_force_below conv{1e-14};
  REQUIRE(relax(p.scene, p.x, minimizer, conv).relaxation.converged());
  jamming_parameters jp;
  jp.dphi_min = 1e-5;
  jp.final_cycle = false;
  const auto r = jamming_search(p.scene, p.x, minimizer, conv, jp);
  REQUIRE(r.status == jamming_status::converged);
  CAPTURE(r.phi_j);
  CHECK(r.phi_j >= 0.63);
  CHECK(r.phi_j <= 0.66);
  CHECK(r.phi_jammed - r.phi_unjammed < 2e-5);  // the last step taken, below 2 dphi_min
  CHECK(r.energy_per_particle_jammed > 1e-16);
}

// not quad: a search is hundreds of minimizations, minutes in software arithmetic
TEST_CASE_TEMPLATE("the jamming search is deterministic: the same start gives the same result to the bit", S, JT_SCALARS_NOT_QUAD) {
  // from 2e-5 below the prepared packing's phi_J, bisection and final cycle included
  const auto& prep = prepared_at_jamming<S>();
  const auto start = below_phi_j(prep);
  fire minimizer;
  const max_force_below conv{force_tolerance<S>()};
  const jamming_parameters jp = fine_search(1e-10);
  auto a = start, b = start;
  const auto ra = jamming_search(a.scene, a.x, minimizer, conv, jp);
  const auto rb = jamming_search(b.scene, b.x, minimizer, conv, jp);
  REQUIRE(ra.status == jamming_status::converged);
  CHECK(ra.minimizations > 10);
  CHECK(ra.phi_j == rb.phi_j);
  CHECK(ra.phi_unjammed == rb.phi_unjammed);
  CHECK(ra.phi_jammed == rb.phi_jammed);
  CHECK(ra.energy_per_particle_jammed == rb.energy_per_particle_jammed);
  CHECK(ra.minimizations == rb.minimizations);
  CHECK(ra.force_evaluations == rb.force_evaluations);
  CHECK(a.x == b.x);
  CHECK(a.scene.box().volume() == b.scene.box().volume());
}

TEST_CASE("the jamming search rejects bad parameters and starts naming the value, and reports a missing bracket") {
  auto p = random_bd_packing<double>(64, 0.50, 3);
  conjugate_gradient cg;
  const max_force_below conv{};
  jamming_parameters jp;
  jp.phi_max = 0.45;  // the start (0.50) is above it
  CHECK_THROWS_WITH_AS((void)jamming_search(p.scene, p.x, cg, conv, jp),
                       doctest::Contains("start packing fraction 0.5"), invalid_input);
  jp.phi_max = 1.5;
  CHECK_THROWS_WITH_AS((void)jamming_search(p.scene, p.x, cg, conv, jp), doctest::Contains("phi_max is 1.5"), invalid_input);
  jp = {};
  jp.dphi_min = 0;
  CHECK_THROWS_WITH_AS((void)jamming_search(p.scene, p.x, cg, conv, jp), doctest::Contains("dphi_min is 0"), invalid_input);
  jp.dphi_min = -1e-6;
  CHECK_THROWS_WITH_AS((void)jamming_search(p.scene, p.x, cg, conv, jp), doctest::Contains("dphi_min is -"), invalid_input);
  jp = {};
  jp.dphi_start = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH_AS((void)jamming_search(p.scene, p.x, cg, conv, jp), doctest::Contains("dphi_start"), invalid_input);
  for (double f : {1.0, -0.1, std::numeric_limits<double>::quiet_NaN()}) {
    jp = {};
    jp.final_decompress_fraction = f;
    CHECK_THROWS_WITH_AS((void)jamming_search(p.scene, p.x, cg, conv, jp), doctest::Contains("final_decompress_fraction is "),
                         invalid_input);
  }
  jp = {};
  jp.phi_min = 0.6;
  jp.phi_max = 0.55;
  CHECK_THROWS_WITH_AS((void)jamming_search(p.scene, p.x, cg, conv, jp), doctest::Contains("phi_min is 0.59999"), invalid_input);
  // a start at or above 1 cannot even be set
  CHECK_THROWS_WITH_AS(set_packing_fraction(p.scene, p.x, 1.2), doctest::Contains("packing fraction is 1.2"),
                       invalid_input);
  CHECK(packing_fraction(p.scene, p.x) == doctest::Approx(0.5).epsilon(1e-14));  // untouched
  // an expected outcome, not an error: compressing an unjammed packing to phi_max = 0.52 finds
  // no jammed state, and the result says so
  jp = {};
  jp.phi_max = 0.52;
  const auto r = jamming_search(p.scene, p.x, cg, conv, jp);
  CHECK(r.status == jamming_status::no_bracket);
  using std::isnan;
  CHECK(isnan(r.phi_j));
  CHECK(r.minimizations > 1);
  CHECK(std::string(to_string(r.status)) == "no_bracket");
}

TEST_CASE("the search's energy thresholds mean one overlap whatever the potential's exponent") {
  // harmonic: the SI's numbers themselves, bit for bit
  CHECK(detail::energy_at_harmonic_overlap(harmonic<double>{}, 1e-16) == 1e-16);
  CHECK(detail::energy_at_harmonic_overlap(power_law<double>{1.0, 2.0}, 1e-6) == 1e-6);
  // a harmonic contact holds 1e-16 at delta = sqrt(2e-16); a Hertzian one there holds (2/5) delta^(5/2)
  const double delta = std::sqrt(2e-16);
  CHECK(detail::energy_at_harmonic_overlap(hertzian<double>{}, 1e-16) == doctest::Approx(0.4 * std::pow(delta, 2.5)).epsilon(1e-12));
  CHECK(detail::energy_at_harmonic_overlap(half_integer_power_law<double, 7>{}, 1e-6) ==
        doctest::Approx(std::pow(std::sqrt(2e-6), 3.5) / 3.5).epsilon(1e-12));
  // epsilon scales the energy, not the overlap: epsilon = 3 gives the overlap of (1e-6 / 3) at epsilon = 1
  hertzian<double> stiff;
  stiff.epsilon = 3;
  CHECK(detail::energy_at_harmonic_overlap(stiff, 1e-6) ==
        doctest::Approx(3 * 0.4 * std::pow(std::sqrt(2e-6 / 3), 2.5)).epsilon(1e-12));
}

TEST_CASE("the extrapolated decompression step is the fraction asked of the distance to phi_J where E = c (phi - phi_J)^alpha") {
  // two minimizations on the curve E/N = c (phi - phi_J)^alpha: the line through (phi, (E/N)^(1/alpha))
  // meets zero at phi_J exactly, whatever c
  for (double alpha : {2.0, 2.5}) {
    const double phi_j = 0.642, c = 0.37, fine = 1e-6;
    jamming_state<double> st;
    st.prev_phi = 0.6440;
    st.phi = 0.6436;
    st.prev_energy = c * std::pow(st.prev_phi - phi_j, alpha);
    st.energy = c * std::pow(st.phi - phi_j, alpha);
    CAPTURE(alpha);
    CHECK(detail::decompression_step(st, alpha, 0.5, fine) == doctest::Approx(0.5 * (st.phi - phi_j)).epsilon(1e-10));
    CHECK(detail::decompression_step(st, alpha, 0.25, fine) == doctest::Approx(0.25 * (st.phi - phi_j)).epsilon(1e-10));
    CHECK(detail::decompression_step(st, alpha, 0.0, fine) == fine);  // the SI's fixed steps
    // never below the fine step: 2e-6 above phi_J, half the distance is 1e-6 ... and a quarter is not taken
    st.prev_phi = phi_j + 4e-6;
    st.phi = phi_j + 2e-6;
    st.prev_energy = c * std::pow(4e-6, alpha);
    st.energy = c * std::pow(2e-6, alpha);
    CHECK(detail::decompression_step(st, alpha, 0.25, fine) == fine);
  }
  // the fine step wherever the two points do not define a rising line
  jamming_state<double> first;  // no minimization before
  first.phi = 0.644;
  first.energy = 1e-6;
  CHECK(detail::decompression_step(first, 2.0, 0.5, 1e-6) == 1e-6);
  jamming_state<double> falling = first;  // energy higher at the lower density: after a rearrangement
  falling.prev_phi = 0.6441;
  falling.prev_energy = 0.5e-6;
  CHECK(detail::decompression_step(falling, 2.0, 0.5, 1e-6) == 1e-6);
  jamming_state<double> zero = falling;  // unjammed before
  zero.prev_energy = 0;
  CHECK(detail::decompression_step(zero, 2.0, 0.5, 1e-6) == 1e-6);
}

TEST_CASE("the extrapolated final decompression ends unjammed at phi_J with a jammed end, in fewer minimizations than fixed steps") {
  // the final cycle from 2e-5 below the prepared packing's phi_J, compressed to E/N > 1e-8, so
  // that the way down is long (hundreds of fixed steps of 1e-6)
  const auto& prep = prepared_at_jamming<double>();
  const auto start = below_phi_j(prep);
  fire minimizer;
  const max_force_below conv{1e-14};
  jamming_parameters jp = fine_search(1e-8);
  auto fixed = start, extrapolated = start;
  const auto rf = jamming_search(fixed.scene, fixed.x, minimizer, conv, jp);
  jp.final_decompress_fraction = 0.5;
  const auto re = jamming_search(extrapolated.scene, extrapolated.x, minimizer, conv, jp);
  REQUIRE(rf.status == jamming_status::converged);
  REQUIRE(re.status == jamming_status::converged);
  CAPTURE(rf.phi_j);
  CAPTURE(re.phi_j);
  CAPTURE(rf.minimizations);
  CAPTURE(re.minimizations);
  CHECK(re.minimizations * 3 < rf.minimizations);
  // on one branch of minima the unjamming point does not depend on the steps taken down to it:
  // this shallow cycle of 64 spheres has no rearrangement on the way down, so the two routes end
  // within one fine step of each other (8e-8 apart), each with a bracket of one fine step (a
  // 3D N = 500 search, with rearrangements, is compared in docs/performance.md)
  CHECK(std::abs(re.phi_j - rf.phi_j) <= 1e-6);
  CHECK(re.phi_jammed - re.phi_j <= 1.01e-6);
  // the bracket is real: the packing left at phi_J is unjammed, and its jammed end was jammed
  CHECK(re.phi_jammed > re.phi_j);
  CHECK(re.energy_per_particle_jammed > 1e-16);
  auto& q = extrapolated;
  CHECK(packing_fraction(q.scene, q.x) == doctest::Approx(re.phi_j).epsilon(1e-14));
  const auto at = rapid_quench(q.scene, q.x, minimizer, conv, re.phi_j);
  REQUIRE(at.relaxation.converged());
  CHECK(at.relaxation.value / 64 <= 1e-16);
}
