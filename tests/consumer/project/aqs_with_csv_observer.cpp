// tests/consumer/project/aqs_with_csv_observer.cpp
// 3D AQS at constant volume with an observer that writes one CSV row per strain step.
#include <jampack/jampack.hpp>
#include <fstream>
#include <iostream>

int main(int argc, char** argv) {
  using namespace jampack;
  const index_type n = 256;
  auto p = random_packing<lees_edwards_box<3>>(bidisperse<>(n), n, 0.68, /*seed=*/3);
  scene s(harmonic<>{}, p.sizes, p.box, verlet_list<3>(0.1));
  conjugate_gradient cg;
  const max_force_below conv{1e-13};
  if (!relax(s, p.x, cg, conv).relaxation.converged()) return 1;  // the unsheared start

  std::ofstream csv(argc > 1 ? argv[1] : "aqs.csv");
  write_csv_header<3>(csv);
  long rows = 0;
  auto observer = [&](const aqs_record<3, double>& rec, const auto& scene, const auto& x) {
    (void)scene;
    (void)x;  // the relaxed configuration, as the protocol holds it
    write_csv_row(csv, rec, 0.0);
    ++rows;
  };
  aqs_parameters ap;
  ap.dgamma = 1e-3;
  ap.gamma_max = 0.02;
  const aqs_result<3, double> out = aqs_shear(s, p.x, cg, conv, ap, constant_volume{}, observer);
  std::cout << "status: " << to_string(out.status) << "\nsteps: " << out.steps << "\nrows: " << rows
            << "\nsigma_xz: " << out.last.observed.shear_stress << "\nkernel: " << s.kernel_name() << "\n";
  return out.status == minimize_status::converged && rows == 20 ? 0 : 1;
}
