#pragma once
/// \file
/// Contacts, coordination number Z and the non-rattler coordination number Z_NR.
///
/// A contact is a pair with r_ij < D_ij (an overlap: the pair carries force), or below the
/// potential's own contact distance where it states one (potential/concepts.hpp). A rattler is a
/// particle with fewer than d + 1 contacts; removing one lowers its partners' counts, so the
/// removal is repeated until no particle below d + 1 is left (O'Hern et al. 2003). Then
/// Z_NR = 2 (contacts among non-rattlers) / (number of non-rattlers), and Z = 2 N_c / N.

#include <utility>
#include <vector>

#include "../core/config.hpp"
#include "../core/vector.hpp"
#include "../potential/concepts.hpp"

namespace jampack {

struct contact_statistics {
  index_type particles = 0;
  index_type contacts = 0;             ///< all overlapping pairs
  index_type non_rattlers = 0;
  index_type rattlers = 0;
  index_type non_rattler_contacts = 0;
  double z = 0;                        ///< 2 contacts / N
  double z_nr = 0;                     ///< 2 non-rattler contacts / non-rattlers (0 if none)
  std::vector<bool> is_rattler;
};

/// Contact statistics of a contact list over N particles in d dimensions.
inline contact_statistics contact_numbers(index_type n, int dim,
                                          const std::vector<std::pair<index_type, index_type>>& pairs) {
  contact_statistics s;
  s.particles = n;
  s.contacts = static_cast<index_type>(pairs.size());
  std::vector<index_type> count(static_cast<std::size_t>(n), 0);
  std::vector<std::vector<index_type>> adj(static_cast<std::size_t>(n));
  for (const auto& [i, j] : pairs) {
    ++count[static_cast<std::size_t>(i)];
    ++count[static_cast<std::size_t>(j)];
    adj[static_cast<std::size_t>(i)].push_back(j);
    adj[static_cast<std::size_t>(j)].push_back(i);
  }
  s.is_rattler.assign(static_cast<std::size_t>(n), false);
  std::vector<index_type> stack;
  for (index_type i = 0; i < n; ++i)
    if (count[static_cast<std::size_t>(i)] < dim + 1) {
      s.is_rattler[static_cast<std::size_t>(i)] = true;
      stack.push_back(i);
    }
  while (!stack.empty()) {  // removing a rattler may make rattlers of its partners
    const index_type i = stack.back();
    stack.pop_back();
    for (index_type j : adj[static_cast<std::size_t>(i)]) {
      if (s.is_rattler[static_cast<std::size_t>(j)]) continue;
      if (--count[static_cast<std::size_t>(j)] < dim + 1) {
        s.is_rattler[static_cast<std::size_t>(j)] = true;
        stack.push_back(j);
      }
    }
  }
  for (const auto& [i, j] : pairs)
    if (!s.is_rattler[static_cast<std::size_t>(i)] && !s.is_rattler[static_cast<std::size_t>(j)]) ++s.non_rattler_contacts;
  for (index_type i = 0; i < n; ++i) s.rattlers += s.is_rattler[static_cast<std::size_t>(i)] ? 1 : 0;
  s.non_rattlers = n - s.rattlers;
  s.z = n > 0 ? 2.0 * s.contacts / n : 0.0;
  s.z_nr = s.non_rattlers > 0 ? 2.0 * s.non_rattler_contacts / s.non_rattlers : 0.0;
  return s;
}

/// The overlapping pairs of a scene at x.
template <class Scene>
std::vector<std::pair<index_type, index_type>> contact_pairs(Scene& scene, const typename Scene::positions_type& x) {
  std::vector<std::pair<index_type, index_type>> pairs;
  scene.for_each_interacting_pair(x, [&](index_type i, index_type j, const auto&, auto r2, auto dij) {
    const auto c = contact_distance(scene.potential(), dij);
    if (r2 < c * c) pairs.emplace_back(i, j);
  });
  return pairs;
}

/// Contact statistics of a scene at x.
template <class Scene>
contact_statistics contact_numbers(Scene& scene, const typename Scene::positions_type& x) {
  return contact_numbers(particle_count(x), Scene::dim, contact_pairs(scene, x));
}

}  // namespace jampack
