#pragma once
/// \file
/// Everything jampack offers, in one include.
#include "boundary.hpp"
#include "core/atomic_file.hpp"
#include "core/null_observer.hpp"
#include "core/random.hpp"
#include "configuration.hpp"
#include "dispersity.hpp"
#include "hard_sphere.hpp"
#include "io.hpp"
#include "minimize.hpp"
#include "neighbor.hpp"
#include "observables.hpp"
#include "potential.hpp"
#include "protocol.hpp"
#include "scene.hpp"
#include "scene/from_record.hpp"
