// cyclic_shear with a bare number where the convergence policy goes.
#include "fixture.hpp"

int main() {
  using namespace jampack;
  auto s = fixture::scene();
  auto x = fixture::positions();
  fire minimizer;
  (void)cyclic_shear(s, x, minimizer, 1e-14, cyclic_parameters{});
}
