#pragma once
/// \file
/// Minimizers (FIRE, FIRE 2.0, conjugate gradient), convergence policies, and objectives.
#include "minimize/concepts.hpp"
#include "minimize/by_name.hpp"
#include "minimize/conjugate_gradient.hpp"
#include "minimize/convergence.hpp"
#include "minimize/driver.hpp"
#include "minimize/fallback.hpp"
#include "minimize/fire.hpp"
#include "minimize/fire2.hpp"
#include "minimize/progress.hpp"
#include "minimize/result.hpp"
#include "objective/concepts.hpp"
#include "objective/energy.hpp"
#include "objective/enthalpy.hpp"
#include "objective/traced.hpp"
