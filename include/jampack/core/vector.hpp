#pragma once
/// \file
/// Vector and matrix types. Positions are a `Dim x N` column-major Eigen matrix, so the
/// coordinates of one particle are contiguous and the whole configuration maps onto one flat
/// vector of `Dim * N` scalars (what the minimizers work on).

#include <Eigen/Core>

#include "config.hpp"

namespace jampack {

template <int Dim, class S>
using vector_t = Eigen::Matrix<S, Dim, 1>;

template <int Dim, class S>
using matrix_t = Eigen::Matrix<S, Dim, Dim>;

template <int Dim, class S>
using positions_t = Eigen::Matrix<S, Dim, Eigen::Dynamic>;

template <class S>
using flat_vector_t = Eigen::Matrix<S, Eigen::Dynamic, 1>;

/// Number of particles held by a positions matrix.
template <class Derived>
inline index_type particle_count(const Eigen::MatrixBase<Derived>& x) {
  return static_cast<index_type>(x.cols());
}

}  // namespace jampack
