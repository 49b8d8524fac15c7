// bench-write-packing: writes one of the benchmark packings (bench/support/packings.hpp) as a
// LAMMPS data file (atom_style sphere; jampack's writer), with its energy per particle and
// pressure from jampack, so that bench/lammps/run.sh runs LAMMPS on exactly the same spheres.
//
//   bench-write-packing relaxed 2000 packing.data     # prints "jampack_energy_per_particle ..."

#include <cstdio>
#include <cstdlib>
#include <string>

#include "support/packings.hpp"

int main(int argc, char** argv) {
  using namespace jampack;
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s relaxed|random N output.data\n", argv[0]);
    return 2;
  }
  const std::string kind = argv[1];
  const auto n = static_cast<index_type>(std::atol(argv[2]));
  try {
    auto p = kind == "relaxed" ? jb::relaxed_bd<double>(n) : jb::random_bd<double>(n);
    scene sc(harmonic<>{}, p.sizes, p.box, verlet_list<3>(0.1));
    positions_t<3, double> f;
    const auto e = sc.evaluate(p.x, f);
    wrap_into_box(p.box, p.x);
    write_lammps_data(argv[3], make_record(p.box, p.sizes, p.x));
    std::printf("jampack_energy_per_particle %.17g\n", e.energy / n);
    std::printf("jampack_pressure %.17g\n", pressure(e, p.box.volume()));
    std::printf("jampack_contacts_per_particle %.6f\n", double(e.contacts) / n);
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "%s: %s\n", argv[0], ex.what());
    return 1;
  }
  return 0;
}
