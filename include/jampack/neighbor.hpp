#pragma once
/// \file
/// Neighbor policies: all pairs, cell list, Verlet list with skin.
#include "neighbor/all_pairs.hpp"
#include "neighbor/cell_grid.hpp"
#include "neighbor/cell_list.hpp"
#include "neighbor/concepts.hpp"
#include "neighbor/verlet_list.hpp"
