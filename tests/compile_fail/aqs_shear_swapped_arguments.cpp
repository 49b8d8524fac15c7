// aqs_shear with the minimizer and the convergence policy swapped.
#include "fixture.hpp"

int main() {
  using namespace jampack;
  auto s = fixture::scene();
  auto x = fixture::positions();
  fire minimizer;
  (void)aqs_shear(s, x, max_force_below{1e-14}, minimizer, aqs_parameters{});
}
