#include <jampack/jampack.hpp>
#include <iostream>

int main() {
  using namespace jampack;
  auto p = random_packing<periodic_box<2>>(bidisperse<>(200), 200, 0.9, 3);
  scene s(harmonic<>{}, p.sizes, p.box, cell_list<2>{});
  std::cout << "pressure: " << pressure(s.energy_and_virial(p.x), s.box().volume()) << "\n";
}
