// isotropic_compression with an observer that takes the wrong arguments.
#include <jampack/jampack.hpp>

int main() {
  using namespace jampack;
  using box = lees_edwards_box<3, double>;
  scene<harmonic<double>, monodisperse<double>, box, all_pairs> s(harmonic<double>{}, {}, box(box::vector_type::Constant(10.0)));
  positions_t<3, double> x = positions_t<3, double>::Zero(3, 2);
  x(0, 1) = 0.9;
  fire minimizer;
  (void)isotropic_compression(s, x, minimizer, max_force_below{1e-14}, 0.7, 1e-3, [](int) {});
}
