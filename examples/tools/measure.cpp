// jampack-measure: energy, pressure, stress tensor, contacts, Z and Z_NR of a configuration.
//
//   jampack-measure --input packing.data [--potential harmonic|hertzian] [--precision double|long-double|quad]

#include "measure_options.hpp"

namespace {

template <int Dim, class S, class Pot>
int measure(const std::string& input) {
  using namespace jampack;
  const auto record = read_configuration<S>(input);
  return with_record_scene<Dim, S, Pot>(record, S(0.1), [&](auto scene) -> int {
    const auto x = positions_of<Dim>(record);
    scene.check_distinct(x);  // also refuses coincident particles
    positions_t<Dim, S> f;
    const auto e = scene.evaluate(x, f);
    const S v = scene.box().volume();
    const auto sigma = stress_tensor(e, v);
    const auto cs = contact_numbers(scene, x);
    const auto n = particle_count(x);
    tools::summary("N", n);
    tools::summary("dim", Dim);
    tools::summary("potential", Pot::name());
    tools::summary("precision", scalar_name<S>());
    tools::summary("kernel", scene.kernel_name());
    tools::summary("phi", packing_fraction(scene, x));
    tools::summary("strain", scene.box().strain());
    tools::summary("energy", e.energy);
    tools::summary("energy_per_particle", e.energy / S(n));
    tools::summary("pressure", pressure(e, v));
    tools::summary(Dim == 3 ? "sigma_xz" : "sigma_xy", shear_stress(e, v));
    tools::summary("mu", macroscopic_friction(e, v));
    for (int a = 0; a < Dim; ++a)
      for (int b = a; b < Dim; ++b) tools::summary(tools::stress_key(a, b), sigma(a, b));
    tools::summary("max_force", f.cwiseAbs().maxCoeff());
    tools::summary("contacts", cs.contacts);
    tools::summary("Z", cs.z);
    tools::summary("Z_NR", cs.z_nr);
    tools::summary("rattlers", cs.rattlers);
    return tools::exit_ok;
  });
}

}  // namespace

int main(int argc, char** argv) {
  return tools::guarded("jampack-measure", [&] {
    const auto desc = tools::measure_options();
    tools::po::variables_map vm;
    if (!tools::parse(argc, argv, desc, vm, tools::measure_usage)) return 0;
    tools::check_measure_options(vm);
    const auto& input = vm["input"].as<std::string>();
    const int dim = jampack::configuration_dimension(input);  // the header alone
    return tools::dispatch(dim, vm["precision"].as<std::string>(), vm["potential"].as<std::string>(),
                           [&]<int Dim, class S, class Pot>() { return measure<Dim, S, Pot>(input); });
  });
}
