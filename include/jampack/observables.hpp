#pragma once
/// \file
/// Observables: stress, pressure, shear stress, friction, packing fraction, contacts, Z, Z_NR.
#include "observables/contacts.hpp"
#include "observables/force_floor.hpp"
#include "observables/packing_fraction.hpp"
#include "observables/sample_average.hpp"
#include "observables/series.hpp"
#include "observables/snapshot.hpp"
#include "observables/steady_state.hpp"
#include "observables/stress.hpp"
