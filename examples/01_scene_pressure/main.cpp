// Compose a scene and print its pressure: the ten-line example of docs/README.md.
//[ scene_pressure
#include <jampack/jampack.hpp>
#include <iostream>

int main() {
  using namespace jampack;
  auto p = random_packing<lees_edwards_box<3>>(bidisperse<>(1000), 1000, 0.70, /*seed=*/1);
  scene s(harmonic<>{}, p.sizes, p.box, verlet_list<3>(/*skin=*/0.1));
  const auto e = s.energy_and_virial(p.x);
  std::cout << "pressure: " << pressure(e, s.box().volume()) << "\n";
}
//]
