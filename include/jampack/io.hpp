#pragma once
/// \file
/// Configuration files: LAMMPS data (atom_style sphere) and extended XYZ.
#include "io/extended_xyz.hpp"
#include "io/lammps_data.hpp"
#include "io/record.hpp"
