#pragma once
/// \file
/// Initial configurations.
#include "configuration/random.hpp"
#include "configuration/random_record.hpp"
