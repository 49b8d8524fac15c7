// A long double potential in a double box: the scene refuses, naming the fix.
#include <jampack/jampack.hpp>

int main() {
  using namespace jampack;
  scene<harmonic<long double>, monodisperse<double>, periodic_box<3, double>, all_pairs> s(
      harmonic<long double>{}, {}, periodic_box<3>::cube(100.0));
  (void)s;
}
