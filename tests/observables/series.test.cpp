// strain_series: appending relax records and analysing the series is steady_state() on the same
// vectors, bit for bit; each record's fields land in their own series, converted to double.

#include <doctest/doctest.h>

#include <jampack/core/random.hpp>
#include <jampack/observables/series.hpp>

#include <cmath>
#include <cstring>
#include <vector>

using namespace jampack;

namespace {

/// The fields of a protocol record that strain_series reads, in long double as a long double
/// run gives them.
struct fake_record {
  long double gamma;
  struct {
    long double phi, pressure, shear_stress, mu;
  } observed;
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same(const steady_value& a, const steady_value& b) {
  return same_bits(a.mean, b.mean) && same_bits(a.sem, b.sem) && same_bits(a.drift, b.drift) && a.points == b.points;
}

}  // namespace

TEST_CASE("strain_series: add() then steady() equals steady_state() on the same vectors, bit for bit") {
  rng r(8);
  strain_series series;
  std::vector<double> g, phi, p, s, mu;
  for (int k = 0; k < 500; ++k) {
    fake_record rec;
    rec.gamma = 1e-3L * k;
    rec.observed.phi = 0.84L + 1e-4L * (long double)r.normal();
    rec.observed.pressure = 1e-3L * (1 + (long double)r.uniform());
    rec.observed.shear_stress = k < 100 ? 1e-5L * k : 1e-3L + 1e-4L * (long double)r.normal();  // overshoot, then flat
    rec.observed.mu = rec.observed.shear_stress / rec.observed.pressure;
    series.add(rec);
    g.push_back(double(rec.gamma));
    phi.push_back(double(rec.observed.phi));
    p.push_back(double(rec.observed.pressure));
    s.push_back(double(rec.observed.shear_stress));
    mu.push_back(double(rec.observed.mu));
  }
  REQUIRE(series.size() == 500);
  CHECK(series.gamma == g);
  CHECK(series.phi == phi);
  CHECK(series.pressure == p);
  CHECK(series.shear_stress == s);
  CHECK(series.mu == mu);
  for (double from : {0.0, 0.2, 0.45}) {
    const auto a = series.steady(from);
    const auto b = steady_state(g, phi, p, s, mu, from);
    CAPTURE(from);
    CHECK(same(a.phi, b.phi));
    CHECK(same(a.pressure, b.pressure));
    CHECK(same(a.shear_stress, b.shear_stress));
    CHECK(same(a.mu, b.mu));
    CHECK(same_bits(a.stress_peak.gamma, b.stress_peak.gamma));
    CHECK(same_bits(a.stress_peak.value, b.stress_peak.value));
    CHECK(same_bits(a.mu_peak.value, b.mu_peak.value));
    CHECK(a.reached() == b.reached());
    CHECK(a.phi.points == long(std::lround(500 - from * 1000)));
  }
}
