#pragma once
/// \file
/// A configuration as files hold it: dimension, box, diameters, species and coordinates, in the
/// scene's scalar. The LAMMPS data and extended XYZ readers and writers go through this record,
/// and helpers turn it into jampack policies (box, polydisperse sizes, positions) and back.

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "../boundary/concepts.hpp"
#include "../boundary/lees_edwards_box.hpp"
#include "../core/error.hpp"
#include "../core/vector.hpp"
#include "../dispersity/bidisperse.hpp"
#include "../dispersity/polydisperse.hpp"

namespace jampack {

template <class S>
struct configuration_record {
  int dim = 3;
  std::array<S, 3> lengths{S(1), S(1), S(1)};
  S tilt = 0;    ///< xy in 2D, xz in 3D, reduced into [-L_x/2, L_x/2)
  S strain = 0;  ///< accumulated shear strain (jampack keeps it; other writers give tilt / L_g)
  std::vector<S> coords;     ///< dim * N, particle after particle
  std::vector<S> diameters;  ///< N
  std::vector<int> types;    ///< N, 1-based: BD small 1, large 2
  std::string sizes_label = "pd";

  index_type size() const noexcept { return static_cast<index_type>(diameters.size()); }
};

/// Species for a list of diameters: with at most two distinct values, 1 for the smaller and 2
/// for the larger (the LAMMPS convention for BD); otherwise 1 for all.
template <class S>
std::vector<int> species_of(const std::vector<S>& d, std::string* label = nullptr) {
  std::vector<S> distinct(d);
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  std::vector<int> t(d.size(), 1);
  if (distinct.size() == 2)
    for (std::size_t i = 0; i < d.size(); ++i) t[i] = d[i] == distinct[1] ? 2 : 1;
  if (label) *label = distinct.size() == 1 ? "mono" : distinct.size() == 2 ? "bd" : "pd";
  return t;
}

/// Record of positions x in `box` with sizes `sizes` (any dispersity).
template <ShearableBoundary Box, class Sizes, class X>
configuration_record<typename Box::scalar_type> make_record(const Box& box, const Sizes& sizes, const X& x) {
  using S = typename Box::scalar_type;
  configuration_record<S> r;
  r.dim = Box::dim;
  for (int k = 0; k < Box::dim; ++k) r.lengths[static_cast<std::size_t>(k)] = box.lengths()[k];
  if (Box::dim == 2) r.lengths[2] = S(1);
  r.tilt = box.tilt();
  r.strain = box.strain();
  const auto n = static_cast<index_type>(x.cols());
  r.coords.resize(static_cast<std::size_t>(Box::dim * n));
  r.diameters.resize(static_cast<std::size_t>(n));
  for (index_type i = 0; i < n; ++i) {
    for (int k = 0; k < Box::dim; ++k) r.coords[static_cast<std::size_t>(Box::dim * i + k)] = x(k, i);
    r.diameters[static_cast<std::size_t>(i)] = sizes.diameter(i);
  }
  r.types = species_of(r.diameters, &r.sizes_label);
  return r;
}

/// The Lees-Edwards box of a record (its strain, hence its tilt). Dim must match the record.
template <int Dim, class S>
lees_edwards_box<Dim, S> box_of(const configuration_record<S>& r) {
  if (r.dim != Dim) detail::throw_invalid("the configuration is ", r.dim, "D but a ", Dim, "D box was asked for");
  vector_t<Dim, S> l;
  for (int k = 0; k < Dim; ++k) l[k] = r.lengths[static_cast<std::size_t>(k)];
  return lees_edwards_box<Dim, S>(l, r.strain);
}

template <int Dim, class S>
positions_t<Dim, S> positions_of(const configuration_record<S>& r) {
  if (r.dim != Dim) detail::throw_invalid("the configuration is ", r.dim, "D but ", Dim, "D positions were asked for");
  positions_t<Dim, S> x(Dim, r.size());
  for (index_type i = 0; i < r.size(); ++i)
    for (int k = 0; k < Dim; ++k) x(k, i) = r.coords[static_cast<std::size_t>(Dim * i + k)];
  return x;
}

template <class S>
polydisperse<S> sizes_of(const configuration_record<S>& r) {
  return polydisperse<S>(r.diameters);
}

/// The record's sizes as two classes, when its diameters take at most two distinct values
/// (bitwise): the same diameters and pair diameters as sizes_of(r), but in the form the packed
/// force kernel runs on (scene::packed_kernel). Empty for three or more distinct diameters.
template <class S>
std::optional<bidisperse<S>> two_class_sizes_of(const configuration_record<S>& r) {
  if (r.diameters.empty()) return std::nullopt;
  const S lo = *std::min_element(r.diameters.begin(), r.diameters.end());
  const S hi = *std::max_element(r.diameters.begin(), r.diameters.end());
  std::vector<std::uint8_t> types(r.diameters.size());
  for (std::size_t i = 0; i < types.size(); ++i) {
    if (r.diameters[i] != lo && r.diameters[i] != hi) return std::nullopt;
    types[i] = r.diameters[i] == lo ? 0 : 1;
  }
  return bidisperse<S>(std::move(types), lo, hi);
}

}  // namespace jampack
