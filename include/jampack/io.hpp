#pragma once
/// \file
/// Configuration files: LAMMPS data (atom_style sphere) and extended XYZ, and the dispatch by
/// extension (io/file.hpp).
#include "io/extended_xyz.hpp"
#include "io/checkpoint.hpp"
#include "io/file.hpp"
#include "io/lammps_data.hpp"
#include "io/record.hpp"
#include "io/trajectory.hpp"
