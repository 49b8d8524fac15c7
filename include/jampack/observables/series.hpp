#pragma once
/// \file
/// The series of a strain path that steady-state analysis reads: strain, packing fraction,
/// pressure, shear stress and friction, one entry per relaxed step (observables/steady_state.hpp).

#include <vector>

#include "steady_state.hpp"

namespace jampack {

struct strain_series {
  std::vector<double> gamma, phi, pressure, shear_stress, mu;

  /// Appends one record of a protocol (relax_record: gamma and the observed snapshot).
  template <class Record>
  void add(const Record& r) {
    gamma.push_back(double(r.gamma));
    phi.push_back(double(r.observed.phi));
    pressure.push_back(double(r.observed.pressure));
    shear_stress.push_back(double(r.observed.shear_stress));
    mu.push_back(double(r.observed.mu));
  }
  std::size_t size() const noexcept { return gamma.size(); }
  /// The steady-state analysis of the window gamma >= from.
  steady_state_summary steady(double from) const { return steady_state(gamma, phi, pressure, shear_stress, mu, from); }
};

}  // namespace jampack
