// relax with the minimizer and the convergence policy swapped: the first error names the order.
#include "fixture.hpp"

int main() {
  using namespace jampack;
  auto s = fixture::scene();
  auto x = fixture::positions();
  fire minimizer;
  (void)relax(s, x, max_force_below{1e-14}, minimizer);
}
