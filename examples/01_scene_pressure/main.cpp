// Compose a scene, relax it and print its pressure: the ten-line example of README.md.
//[ scene_pressure
#include <jampack/jampack.hpp>
#include <iostream>

int main() {
  using namespace jampack;
  auto p = random_packing<lees_edwards_box<3>>(bidisperse<>(1000), 1000, 0.70, /*seed=*/1);
  scene s(harmonic<>{}, p.sizes, p.box, verlet_list<3>(/*skin=*/0.1));
  conjugate_gradient cg;
  const auto r = relax(s, p.x, cg, max_force_below{1e-14});
  std::cout << "status: " << to_string(r.relaxation.status) << "\npressure: " << r.observed.pressure << "\n";
}
//]
