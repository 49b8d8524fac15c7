#pragma once
/// \file
/// Protocols: relaxation, AQS shear (uniform, cyclic) in any ensemble, compression, jamming search.
#include "protocol/aqs_shear.hpp"
#include "protocol/checkpoint.hpp"
#include "protocol/compression.hpp"
#include "protocol/concepts.hpp"
#include "protocol/hard_sphere_mc.hpp"
#include "protocol/jamming_search.hpp"
#include "protocol/preparation.hpp"
#include "protocol/record_csv.hpp"
#include "protocol/relax.hpp"
#include "protocol/samples.hpp"
#include "protocol/ensemble.hpp"
