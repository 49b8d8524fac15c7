#pragma once
/// \file
/// One CSV row per relaxed configuration (relax_record): the time series the programs write
/// and a research code's observer can write the same way. Columns: step, gamma, energy per
/// particle, pressure, the stress tensor's upper triangle, shear stress, mu, phi, Z, Z_NR,
/// rattlers, the relaxation's residual, pressure error, cost and status, then wall and CPU time.

#include <ctime>
#include <limits>
#include <ostream>

#include "relax.hpp"

namespace jampack {

template <int Dim>
void write_csv_header(std::ostream& o) {
  const char axis[] = {'x', 'y', 'z'};
  o << "step,gamma,energy_per_particle,pressure";
  for (int a = 0; a < Dim; ++a)
    for (int b = a; b < Dim; ++b) o << ",stress_" << axis[a] << axis[b];
  o << ",shear_stress,mu,phi,Z,Z_NR,rattlers,max_force,pressure_error,force_evals,iterations,status,wall_s,cpu_s\n";
}

/// A row of `r`, scalars with max_digits10 digits (they read back bit for bit); cpu_s is this
/// process's CPU time.
template <int Dim, class S>
void write_csv_row(std::ostream& o, const relax_record<Dim, S>& r, double wall_s) {
  o.precision(std::numeric_limits<double>::max_digits10);
  const auto& s = r.observed;
  o << r.step << "," << double(r.gamma) << "," << double(s.energy_per_particle) << "," << double(s.pressure);
  for (int a = 0; a < Dim; ++a)
    for (int b = a; b < Dim; ++b) o << "," << double(s.stress(a, b));
  o << "," << double(s.shear_stress) << "," << double(s.mu) << "," << double(s.phi) << "," << s.contacts.z << ","
    << s.contacts.z_nr << "," << s.contacts.rattlers << "," << double(r.relaxation.max_force) << ","
    << double(r.relaxation.pressure_error) << "," << r.relaxation.force_evaluations << "," << r.relaxation.iterations << ","
    << to_string(r.relaxation.status) << "," << wall_s << "," << double(std::clock()) / CLOCKS_PER_SEC << "\n";
}

/// The isotropic equation of state, one row per compression step of sample `sample`
/// (isotropic_compression's records): phi, phi / phi_start - 1, pressure, E/N, Z, Z_NR, the
/// residual and the status.
inline void write_eos_csv_header(std::ostream& o) {
  o << "sample,phi,phi_over_phi_J_minus_1,pressure,energy_per_particle,Z,Z_NR,max_force,status\n";
}
template <int Dim, class S>
void write_eos_csv_row(std::ostream& o, int sample, const relax_record<Dim, S>& r, S phi_start) {
  o.precision(std::numeric_limits<double>::max_digits10);
  o << sample << "," << double(r.observed.phi) << "," << double(r.observed.phi / phi_start - 1) << "," << double(r.observed.pressure)
    << "," << double(r.observed.energy_per_particle) << "," << r.observed.contacts.z << "," << r.observed.contacts.z_nr << ","
    << double(r.relaxation.max_force) << "," << to_string(r.relaxation.status) << "\n";
}

}  // namespace jampack
