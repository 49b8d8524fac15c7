// The small valid scene the protocol misuse cases call protocols on: two spheres in a 3D
// Lees-Edwards box, a FIRE minimizer. Everything here compiles; only the call in each case fails.
#include <jampack/jampack.hpp>

namespace fixture {
using box = jampack::lees_edwards_box<3, double>;
using scene_type = jampack::scene<jampack::harmonic<double>, jampack::monodisperse<double>, box, jampack::all_pairs>;
inline scene_type scene() { return scene_type(jampack::harmonic<double>{}, {}, box(box::vector_type::Constant(10.0))); }
inline jampack::positions_t<3, double> positions() {
  jampack::positions_t<3, double> x = jampack::positions_t<3, double>::Zero(3, 2);
  x(0, 1) = 0.9;
  return x;
}
}  // namespace fixture
