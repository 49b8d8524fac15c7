// A 2D Verlet list in a 3D scene: the scene refuses at the declaration, naming the fix.
#include <jampack/jampack.hpp>

int main() {
  using namespace jampack;
  using box = lees_edwards_box<3, double>;
  scene<harmonic<double>, monodisperse<double>, box, verlet_list<2, double>> s(harmonic<double>{}, {},
                                                                              box(box::vector_type::Constant(10.0)));
  (void)s;
}
