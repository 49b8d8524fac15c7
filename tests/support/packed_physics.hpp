#pragma once
// The packed kernel (serial or threaded) against the generic pair loop on one configuration.

#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include <jampack/jampack.hpp>

namespace jt {

/// Largest difference between the scene's kernel and its generic loop, each against its own
/// scale: eps times the box length (ghost images and rounded nearest images both lose an ulp of
/// L per separation) times the sum of pair force magnitudes that enter the quantity.
template <class Scene, class X>
void require_generic_loop_physics(Scene& scene, const X& x) {
  using jampack::want_all;
  jampack::positions_t<Scene::dim, double> fp, fg;
  const auto ep = scene.template compute<want_all>(x, &fp);
  const auto eg = scene.template compute_generic<want_all>(x, &fg);
  const double eps = std::numeric_limits<double>::epsilon();
  const double length = scene.box().lengths().maxCoeff();
  const double fscale = fg.cwiseAbs().sum() + 1;
  REQUIRE(eg.contacts > 0);
  CHECK(ep.contacts == eg.contacts);
  CHECK(std::abs(ep.energy - eg.energy) <= 64 * eps * (std::abs(eg.energy) + length * fscale));
  CHECK((fp - fg).cwiseAbs().maxCoeff() <= 64 * eps * length * (1 + fg.cwiseAbs().maxCoeff()) * 12);
  CHECK((ep.virial - eg.virial).cwiseAbs().maxCoeff() <= 64 * eps * length * length * fscale);
}

}  // namespace jt
