#pragma once
/// \file
/// The scene of a configuration record, with the fastest layout that computes its physics: a
/// record whose diameters take at most two values gets two size classes (tables of the pair
/// classes in the packed SIMD kernel, where it can run for the scalar and the potential), any
/// other (the paper's PD model) per-particle diameters, which the packed kernel reads along with
/// the positions (about 5% dearer per evaluation: docs/performance.md). Both give the same
/// energies and forces; scene.kernel_name() says which loop runs.

#include <utility>

#include "../boundary/lees_edwards_box.hpp"
#include "../dispersity/bidisperse.hpp"
#include "../dispersity/polydisperse.hpp"
#include "../io/record.hpp"
#include "../neighbor/verlet_list.hpp"
#include "../scene.hpp"

namespace jampack {

/// The scene of a record with per-particle diameters: Lees-Edwards box, Verlet list.
template <int Dim, class S, class Pot>
using record_scene = scene<Pot, polydisperse<S>, lees_edwards_box<Dim, S>, verlet_list<Dim, S>>;

/// The same scene with two size classes (the packed kernel's layout).
template <int Dim, class S, class Pot>
using two_class_record_scene = scene<Pot, bidisperse<S>, lees_edwards_box<Dim, S>, verlet_list<Dim, S>>;

/// Calls body(scene) with the fastest scene for record r: the two-class scene where r's
/// diameters take at most two values and the packed kernel runs for S and Pot, else
/// record_scene. The body is instantiated for both, so it must be generic in the scene.
template <int Dim, class S, class Pot, class Body>
decltype(auto) with_record_scene(const configuration_record<S>& r, S skin, Body&& body, Pot potential = {}) {
  if constexpr (two_class_record_scene<Dim, S, Pot>::packed_kernel) {
    if (auto sizes = two_class_sizes_of(r))
      return body(two_class_record_scene<Dim, S, Pot>(potential, std::move(*sizes), box_of<Dim>(r), verlet_list<Dim, S>(skin)));
  }
  return body(record_scene<Dim, S, Pot>(potential, sizes_of(r), box_of<Dim>(r), verlet_list<Dim, S>(skin)));
}

}  // namespace jampack
