#pragma once
/// \file
/// Initial configurations.
#include "configuration/random.hpp"
