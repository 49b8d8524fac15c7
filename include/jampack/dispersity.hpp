#pragma once
/// \file
/// Dispersity policies: monodisperse, bidisperse, polydisperse, and the paper's size sets.
#include "dispersity/bidisperse.hpp"
#include "dispersity/by_name.hpp"
#include "dispersity/concepts.hpp"
#include "dispersity/monodisperse.hpp"
#include "dispersity/polydisperse.hpp"
