// AQS on a periodic_box, which has no strain: the protocol refuses at compile time and names the
// boundary to use instead.
#include <jampack/jampack.hpp>

int main() {
  using namespace jampack;
  using box = periodic_box<3, double>;
  scene<harmonic<double>, monodisperse<double>, box, all_pairs> s(harmonic<double>{}, {}, box::cube(100.0));
  positions_t<3, double> x = positions_t<3, double>::Zero(3, 2);
  x(0, 1) = 2;
  conjugate_gradient cg;
  aqs_step(s, x, cg, max_force_below{}, 1e-3);
}
