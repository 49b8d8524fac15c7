// isotropic_compression with an observer that takes the wrong arguments.
#include "fixture.hpp"

int main() {
  using namespace jampack;
  auto s = fixture::scene();
  auto x = fixture::positions();
  fire minimizer;
  (void)isotropic_compression(s, x, minimizer, max_force_below{1e-14}, 0.7, 1e-3, [](int) {});
}
