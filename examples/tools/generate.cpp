// jampack-generate: a random configuration of N spheres at packing fraction phi, written as a
// LAMMPS data file (or extended XYZ when --output ends in .xyz).
//
//   jampack-generate --dim 3 --sizes bd --N 2000 --phi 0.66 --seed 1 --output packing.data

#include "cli.hpp"

namespace {

template <int Dim, class Sizes>
int generate(Sizes sizes, int n, double phi, std::uint64_t seed, const std::string& output) {
  using namespace jampack;
  auto p = random_packing<lees_edwards_box<Dim, double>>(std::move(sizes), n, phi, seed);
  wrap_into_box(p.box, p.x);
  const auto record = make_record(p.box, p.sizes, p.x);
  write_configuration(output, record);
  tools::summary("N", n);
  tools::summary("dim", Dim);
  tools::summary("sizes", record.sizes_label);
  tools::summary("phi", packing_fraction<Dim>(p.sizes, n, p.box.volume()));
  tools::summary("box_length", p.box.lengths()[0]);
  tools::summary("seed", seed);
  tools::summary("output", output);
  return tools::exit_ok;
}

template <int Dim>
int generate_sizes(const std::string& kind, int n, double phi, std::uint64_t seed, const std::string& output) {
  return jampack::with_sizes_named<double>(kind, n, seed, [&](auto sizes) { return generate<Dim>(std::move(sizes), n, phi, seed, output); });
}

}  // namespace

int main(int argc, char** argv) {
  return tools::guarded("jampack-generate", [&] {
    tools::po::options_description desc("Options");
    desc.add_options()("help,h", "show this help")
        ("dim", tools::po::value<int>()->default_value(3), "dimension, 2 or 3")
        ("sizes", tools::po::value<std::string>()->default_value("bd"), "mono | bd (1.0/1.4, 50:50) | pd (P(D)~D^-3, mean 1)")
        ("N", tools::po::value<int>()->default_value(2000), "number of particles (>= 2)")
        ("phi", tools::po::value<double>()->default_value(0.66), "packing fraction, in (0, 1)")
        ("seed", tools::po::value<std::uint64_t>()->default_value(1), "random seed")
        ("output", tools::po::value<std::string>()->required(), "output file (.data LAMMPS, .xyz extended XYZ)");
    tools::po::variables_map vm;
    if (!tools::parse(argc, argv, desc, vm, "jampack-generate: random configuration of soft spheres")) return 0;
    const int dim = vm["dim"].as<int>();
    const int n = vm["N"].as<int>();
    const double phi = vm["phi"].as<double>();
    const auto& sizes = vm["sizes"].as<std::string>();
    tools::require_name(vm, "sizes", [](const std::string& s) { return s == "mono" || s == "bd" || s == "pd"; },
                        jampack::size_distribution_names);
    if (n < 2) jampack::detail::throw_invalid("--N is ", n, "; a packing needs N >= 2");
    tools::check_memory_for(n);
    if (!(phi > 0 && phi < 1)) jampack::detail::throw_invalid("--phi is ", phi, "; it must lie in (0, 1)");
    const auto seed = vm["seed"].as<std::uint64_t>();
    const auto& out = vm["output"].as<std::string>();
    if (dim == 2) return generate_sizes<2>(sizes, n, phi, seed, out);
    if (dim == 3) return generate_sizes<3>(sizes, n, phi, seed, out);
    jampack::detail::throw_invalid("--dim is ", dim, "; choose 2 or 3");
  });
}
