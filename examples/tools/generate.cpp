// jampack-generate: a random configuration of N spheres at packing fraction phi, written as a
// LAMMPS data file (or extended XYZ when --output ends in .xyz).
//
//   jampack-generate --dim 3 --sizes bd --N 2000 --phi 0.66 --seed 1 --output packing.data

#include "generate_options.hpp"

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
    const auto desc = tools::generate_options();
    tools::po::variables_map vm;
    if (!tools::parse(argc, argv, desc, vm, tools::generate_usage)) return 0;
    tools::check_generate_options(vm);
    const int dim = vm["dim"].as<int>();
    const int n = vm["N"].as<int>();
    const double phi = vm["phi"].as<double>();
    const auto& sizes = vm["sizes"].as<std::string>();
    const auto seed = vm["seed"].as<std::uint64_t>();
    const auto& out = vm["output"].as<std::string>();
    if (dim == 2) return generate_sizes<2>(sizes, n, phi, seed, out);
    if (dim == 3) return generate_sizes<3>(sizes, n, phi, seed, out);
    jampack::detail::throw_invalid("--dim is ", dim, "; choose 2 or 3");
  });
}
