#pragma once
/// \file
/// Protocols: AQS shear (uniform, cyclic) in any ensemble.
#include "protocol/aqs_shear.hpp"
#include "protocol/ensemble.hpp"
