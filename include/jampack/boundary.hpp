#pragma once
/// \file
/// Boundaries: periodic box and Lees-Edwards (sheared periodic) box.
#include "boundary/affine.hpp"
#include "boundary/concepts.hpp"
#include "boundary/lees_edwards_box.hpp"
#include "boundary/periodic_box.hpp"
