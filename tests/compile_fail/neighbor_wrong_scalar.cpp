// A double Verlet list in a long double scene: the scene refuses, naming the fix.
#include <jampack/jampack.hpp>

int main() {
  using namespace jampack;
  using box = lees_edwards_box<3, long double>;
  scene<harmonic<long double>, monodisperse<long double>, box, verlet_list<3, double>> s(
      harmonic<long double>{}, {}, box(box::vector_type::Constant(10.0L)));
  (void)s;
}
