#pragma once
/// \file
/// Thermal hard spheres: the system, event-driven MD, swap Monte Carlo, their hybrid, pressures
/// and the preparations that hand configurations to the T = 0 protocols.
#include "hard_sphere/bucket_calendar.hpp"
#include "hard_sphere/collision.hpp"
#include "hard_sphere/edmd.hpp"
#include "hard_sphere/event_calendar.hpp"
#include "hard_sphere/hybrid.hpp"
#include "hard_sphere/preparation.hpp"
#include "hard_sphere/relaxation.hpp"
#include "hard_sphere/pressure.hpp"
#include "hard_sphere/sampling.hpp"
#include "hard_sphere/swap_mc.hpp"
#include "hard_sphere/system.hpp"
