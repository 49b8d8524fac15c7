#pragma once
/// \file
/// A configuration as files hold it: dimension, box, diameters, species and coordinates, in the
/// scene's scalar. The LAMMPS data and extended XYZ readers and writers go through this record,
/// and helpers turn it into jampack policies (box, polydisperse sizes, positions) and back.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "../boundary/concepts.hpp"
#include "../boundary/lees_edwards_box.hpp"
#include "../core/error.hpp"
#include "../core/vector.hpp"
#include "../dispersity/bidisperse.hpp"
#include "../dispersity/concepts.hpp"
#include "../dispersity/polydisperse.hpp"
#include "detail/text.hpp"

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

namespace detail {

/// Limits that keep a box inside what lees_edwards_box computes with: the tilt reduction rounds
/// strain * L_g / L_x to a 64-bit integer, so a strain whose tilt is more than 2^40 box lengths
/// L_x is refused, and so is a box whose aspect ratio exceeds 2^20. No simulation comes near
/// these; a file that does is garbage. (Coordinates are not limited: jampack's own files keep
/// unwrapped positions, and the tests write values up to 1e30 on purpose.)
inline constexpr double max_aspect_ratio = 0x1p20;
inline constexpr double max_box_lengths = 0x1p40;

template <class S>
S longest_length(const configuration_record<S>& r) {
  S l = r.lengths[0];
  for (int k = 1; k < r.dim; ++k) l = std::max(l, r.lengths[static_cast<std::size_t>(k)]);
  return l;
}

/// The box part of check_record: lengths, aspect ratio, tilt and strain.
template <class S>
void check_record_box(const configuration_record<S>& r) {
  using std::abs;
  using std::isfinite;
  if (r.dim != 2 && r.dim != 3) throw_invalid("configuration dimension is ", r.dim, "; it must be 2 or 3");
  S shortest = r.lengths[0];
  for (int k = 0; k < r.dim; ++k) {
    const S l = r.lengths[static_cast<std::size_t>(k)];
    if (!(l >= std::numeric_limits<S>::min()) || !isfinite(l))
      throw_invalid("box length along axis ", k, " is ", l, "; it must be finite and > 0 (a normal number)");
    shortest = std::min(shortest, l);
  }
  if (longest_length(r) > S(max_aspect_ratio) * shortest)
    throw_invalid("box lengths ", shortest, " and ", longest_length(r), " differ by more than a factor 2^20");
  if (!isfinite(r.tilt)) throw_invalid("box tilt is ", r.tilt, "; it must be finite");
  if (!isfinite(r.strain)) throw_invalid("strain is ", r.strain, "; it must be finite");
  const S lg = r.lengths[static_cast<std::size_t>(r.dim - 1)];
  if (!(abs(r.strain) <= S(max_box_lengths) * (r.lengths[0] / lg)))
    throw_invalid("strain is ", r.strain, "; its tilt strain * L_g is more than 2^40 box lengths L_x");
}

}  // namespace detail

/// Throws invalid_input unless the record is one that the writers can write and the readers read
/// back to the same bits: dim 2 or 3; dim x N coordinates, N diameters and N types; finite box
/// lengths > 0, tilt and strain; finite coordinates; finite diameters > 0; types >= 1; a sizes
/// label of one word; and the box inside the limits of detail::max_box_lengths.
/// The writers call it first, so no file is written that jampack would refuse to read, and the
/// readers call it last.
template <class S>
void check_record(const configuration_record<S>& r) {
  using std::isfinite;
  if (r.dim != 2 && r.dim != 3) detail::throw_invalid("configuration dimension is ", r.dim, "; it must be 2 or 3");
  const std::size_t n = r.diameters.size();
  if (n > static_cast<std::size_t>(std::numeric_limits<index_type>::max()))
    detail::throw_invalid("configuration holds ", n, " particles, more than jampack's limit of ", std::numeric_limits<index_type>::max());
  if (r.coords.size() != static_cast<std::size_t>(r.dim) * n)
    detail::throw_invalid("configuration has ", r.coords.size(), " coordinates for ", n, " particles in ", r.dim, "D (", r.dim, " each)");
  if (r.types.size() != n) detail::throw_invalid("configuration has ", r.types.size(), " types for ", n, " particles");
  detail::check_record_box(r);
  for (std::size_t i = 0; i < r.coords.size(); ++i)
    if (!isfinite(r.coords[i]))
      detail::throw_invalid("coordinate ", i % static_cast<std::size_t>(r.dim), " of particle ", i / static_cast<std::size_t>(r.dim), " is ",
                            r.coords[i], "; coordinates must be finite");
  for (std::size_t i = 0; i < n; ++i) {
    if (!(r.diameters[i] > 0) || !isfinite(r.diameters[i]))
      detail::throw_invalid("diameter of particle ", i, " is ", r.diameters[i], "; diameters must be finite and > 0");
    if (r.types[i] < 1) detail::throw_invalid("type of particle ", i, " is ", r.types[i], "; types are 1, 2, ...");
  }
  if (!detail::is_label(r.sizes_label))
    detail::throw_invalid("sizes label '", detail::shown(r.sizes_label), "' is not a word of letters, digits, '_', '-' and '.'");
}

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
  static_assert(Dispersity<Sizes>, "make_record needs a dispersity policy (monodisperse, bidisperse, polydisperse)");
  sizes.check(static_cast<index_type>(x.cols()));  // sizes for every column of x, or invalid_input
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
  if (r.coords.size() != static_cast<std::size_t>(Dim) * r.diameters.size())
    detail::throw_invalid("configuration has ", r.coords.size(), " coordinates for ", r.diameters.size(), " particles in ", Dim, "D");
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
