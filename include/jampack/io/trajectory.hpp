#pragma once
/// \file
/// Multi-frame extended XYZ trajectories that OVITO and ASE read: one frame per call, each with
/// the cell (`Lattice`, the shear tilt in it), `strain`, `step` and, per particle, species,
/// position (wrapped into the box), radius, the net force on it, its number of contacts and
/// whether it is a rattler (observables/contacts.hpp). The file is written under a temporary
/// name and appears whole at commit(): a run that fails or is killed leaves no half trajectory.

#include <string>

#include "../boundary/affine.hpp"
#include "../core/atomic_file.hpp"
#include "../observables/contacts.hpp"
#include "../scene/evaluation.hpp"
#include "extended_xyz.hpp"
#include "record.hpp"

namespace jampack {

class trajectory_writer {
 public:
  /// Opens `path` (throws invalid_input if it cannot be written); every `every`-th frame offered
  /// is kept (every >= 1).
  trajectory_writer(const std::string& path, long every) : m_file(path), m_every(every) {
    if (every < 1) detail::throw_invalid("trajectory: frame interval is ", every, "; it must be >= 1");
  }

  /// Offers the frame of protocol step `step`; written when step is a multiple of `every`.
  template <class Scene>
  void offer(Scene& scene, const typename Scene::positions_type& x, long step) {
    if (step % m_every == 0) write(scene, x, step);
  }

  /// Writes the frame of the scene at x now.
  template <class Scene>
  void write(Scene& scene, typename Scene::positions_type x, long step) {
    using S = typename Scene::scalar_type;
    typename Scene::positions_type f;
    (void)scene.template compute<want_forces>(x, &f);
    const auto pairs = contact_pairs(scene, x);
    const auto stats = contact_numbers(particle_count(x), Scene::dim, pairs);
    std::vector<int> contacts(static_cast<std::size_t>(particle_count(x)), 0);
    for (const auto& [i, j] : pairs) {
      ++contacts[static_cast<std::size_t>(i)];
      ++contacts[static_cast<std::size_t>(j)];
    }
    wrap_into_box(scene.box(), x);
    const auto r = make_record(scene.box(), scene.dispersity(), x);
    auto& o = m_file.stream();
    const auto fmt = [](S v) { return detail::format_scalar(v); };
    o << r.size() << "\n" << detail::xyz_lattice(r) << " Properties=species:S:1:pos:R:3:radius:R:1:force:R:3:contacts:I:1:rattler:I:1 pbc=\""
      << (r.dim == 3 ? "T T T" : "T T F") << "\" dim=" << r.dim << " sizes=" << r.sizes_label << " strain=" << fmt(r.strain) << " step=" << step << "\n";
    for (index_type i = 0; i < r.size(); ++i) {
      const auto u = static_cast<std::size_t>(i);
      o << r.types[u];
      for (int k = 0; k < 3; ++k) o << " " << (k < r.dim ? fmt(r.coords[u * std::size_t(r.dim) + std::size_t(k)]) : "0");
      o << " " << fmt(r.diameters[u] / S(2));
      for (int k = 0; k < 3; ++k) o << " " << (k < r.dim ? fmt(f(k, i)) : "0");
      o << " " << contacts[u] << " " << (stats.is_rattler[u] ? 1 : 0) << "\n";
    }
    ++m_frames;
  }

  long frames() const noexcept { return m_frames; }
  /// Moves the finished trajectory into place.
  void commit() { m_file.commit(); }

 private:
  atomic_file m_file;
  long m_every;
  long m_frames = 0;
};

}  // namespace jampack
