// tests/consumer/project/relax_pd_hertzian_2d.cpp
// A 2D polydisperse Hertzian packing relaxed by FIRE: what relax returns and how to read it.
#include <jampack/jampack.hpp>
#include <iostream>

int main() {
  using namespace jampack;
  const index_type n = 400;
  // the paper's PD sizes, P(D) ~ D^-3 with mean 1, uniform positions at phi = 0.86 (jammed in 2D)
  auto p = random_packing<lees_edwards_box<2>>(paper_polydisperse<>(n, /*seed=*/7), n, 0.86, /*seed=*/7);
  scene s(hertzian<>{}, p.sizes, p.box, verlet_list<2>(/*skin=*/0.1));
  fire minimizer;
  const relax_record<2, double> r = relax(s, p.x, minimizer, max_force_below{1e-13});
  // r.relaxation: how the minimization ended; r.observed: the relaxed configuration's observables
  std::cout << "status: " << to_string(r.relaxation.status) << "\n"
            << "max_force: " << r.relaxation.max_force << "\n"
            << "force_evaluations: " << r.relaxation.force_evaluations << "\n"
            << "kernel: " << s.kernel_name() << "\n"
            << "pressure: " << r.observed.pressure << "\n"
            << "Z_NR: " << r.observed.contacts.z_nr << " (" << r.observed.contacts.rattlers << " rattlers)\n";
  return r.relaxation.converged() && r.observed.pressure > 0 ? 0 : 1;
}
