// Reduced pressure beta P / rho: the equations of state against independent forms, and EDMD's
// collision virial against swap MC's contact value and against BMCSL.
#include <doctest/doctest.h>

#include <jampack/hard_sphere.hpp>
#include <jampack/dispersity/polydisperse.hpp>

#include <cmath>
#include <numbers>

using namespace jampack;

TEST_CASE("BMCSL is Carnahan-Starling for equal spheres and the xi-moment form for mixtures") {
  for (double phi : {0.1, 0.3, 0.45, 0.5}) {
    const double cs = (1 + phi + phi * phi - phi * phi * phi) / std::pow(1 - phi, 3);
    CHECK(bmcsl_reduced_pressure(std::vector<double>(10, 1.3), phi) == doctest::Approx(cs).epsilon(1e-13));
    // mixture, from the number density: xi_k = (pi/6) rho <D^k>
    const std::vector<double> d = {1.0, 1.4, 1.4, 0.9, 1.1};
    double m[4] = {0, 0, 0, 0};
    for (double x : d) for (int k = 0; k < 4; ++k) m[k] += std::pow(x, k) / 5;
    const double rho = phi / (std::numbers::pi / 6 * m[3]);
    double xi[4];
    for (int k = 0; k < 4; ++k) xi[k] = std::numbers::pi / 6 * rho * m[k];
    const double z = 1 / (1 - xi[3]) + 3 * xi[1] * xi[2] / (xi[0] * std::pow(1 - xi[3], 2)) +
                     (3 - xi[3]) * std::pow(xi[2], 3) / (xi[0] * std::pow(1 - xi[3], 3));
    CHECK(bmcsl_reduced_pressure(d, phi) == doctest::Approx(z).epsilon(1e-13));
  }
  CHECK_THROWS_AS(bmcsl_reduced_pressure(std::vector<double>{1.0}, 1.2), invalid_input);
}

namespace {

struct measured {
  block_estimate md, mc;
  double bmcsl;
};

// EDMD (Andersen, nu = 0.1) and swap MC from the same LS start; Z in 20 blocks each (EDMD: 50
// collisions per particle, MC: 100 sweeps, one contact sample each, long against the pressure's correlation time).
measured measure(const std::vector<double>& d, double phi, std::uint64_t seed) {
  measured out;
  auto start = random_hard_spheres<3>(d, phi, seed);
  out.bmcsl = bmcsl_reduced_pressure(d, phi);
  {
    auto sys = start;
    edmd_parameters p;
    p.andersen_rate = 0.1;
    p.seed = seed;
    edmd<3> md(sys, p);
    edmd_stop eq;
    eq.collisions = 40L * sys.size();
    md.run(eq);
    std::vector<double> z;
    for (int b = 0; b < 20; ++b) {
      edmd_stop s;
      s.collisions = 100L * sys.size();
      z.push_back(md.run(s).run.reduced_pressure());
    }
    out.md = block_average(z);
  }
  {
    auto sys = start;
    swap_mc_parameters p;
    p.seed = seed + 1;
    swap_mc<3> mc(sys, p);
    mc.adapt(200);
    mc.run(500);
    const contact_pressure contact(0.08, 16);
    std::vector<double> z;
    for (int b = 0; b < 20; ++b) {
      double acc = 0;
      for (int s = 0; s < 100; ++s) {
        mc.run(1);
        acc += contact.sample(sys);
      }
      z.push_back(acc / 100);
    }
    out.mc = block_average(z);
  }
  return out;
}

void check_agreement(const measured& m, const char* what) {
  const double sigma_pair = std::hypot(m.md.error, m.mc.error);
  MESSAGE(what << ": EDMD " << m.md.mean << " +- " << m.md.error << ", MC " << m.mc.mean << " +- " << m.mc.error
               << ", BMCSL " << m.bmcsl);
  CHECK(std::abs(m.md.mean - m.mc.mean) < 4 * sigma_pair);
  CHECK(std::abs(m.md.mean - m.bmcsl) < 4 * m.md.error);
  CHECK(std::abs(m.mc.mean - m.bmcsl) < 4 * m.mc.error);
  // the error bars are small enough for the comparison to mean something
  CHECK(m.md.error < 0.01 * m.bmcsl);
  CHECK(m.mc.error < 0.01 * m.bmcsl);
}

}  // namespace

TEST_CASE("beta P / rho of EDMD (collision virial) and swap MC (contact value) match BMCSL at phi = 0.30, BD, N = 300") {
  std::vector<double> d(300, 1.0);
  for (std::size_t i = 150; i < 300; ++i) d[i] = 1.4;  // the paper's BD: 1.0 and 1.4, 50:50
  check_agreement(measure(d, 0.30, 3), "BD phi 0.30");
}

TEST_CASE("beta P / rho of EDMD (collision virial) and swap MC (contact value) match BMCSL at phi = 0.45, PD, N = 300") {
  check_agreement(measure(paper_polydisperse<double>(300, 9).diameters(), 0.45, 5), "PD phi 0.45");
}
