#pragma once
/// \file
/// Pair potentials: harmonic, Hertzian, general exponent.
#include "potential/concepts.hpp"
#include "potential/harmonic.hpp"
#include "potential/hertzian.hpp"
#include "potential/power_law.hpp"
