#pragma once
/// \file
/// Checkpoints of the long protocols: what a run must keep to continue bit for bit, and when to
/// write it.
///
/// A protocol's resumable form (jamming_search, aqs_shear, cyclic_shear, mechanical_annealing
/// with a state argument) calls its hook between two minimizations. There the whole run is the
/// scene (box lengths and strain; the neighbor list, which is a function of the positions and
/// box of its last build), the positions, and the protocol's state: no minimizer state crosses
/// that point, since every minimization starts afresh. save_scene / save_state put these into a
/// `checkpoint` (io/checkpoint.hpp) to the bit; load_scene / load_state read them back into a
/// scene made as the first run made it (same record, same options). `checkpoint_schedule`
/// decides when a hook writes: every S seconds of wall time or every n hook calls.
///
/// The fields of each state are listed once, in checkpoint_fields(value, field), which both
/// directions walk.

#include <algorithm>
#include <chrono>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "../boundary/concepts.hpp"
#include "../io/checkpoint.hpp"
#include "../observables/series.hpp"
#include "aqs_shear.hpp"
#include "jamming_search.hpp"
#include "preparation.hpp"

namespace jampack {

// ---- the fields of each record and state, in one list per type

template <class S, class F>
void checkpoint_fields(minimize_result<S>& r, F&& f) {
  f("status", r.status);
  f("iterations", r.iterations);
  f("force_evaluations", r.force_evaluations);
  f("value", r.value);
  f("max_force", r.max_force);
  f("rms_force", r.rms_force);
  f("balanced_fraction", r.balanced_fraction);
  f("pressure_error", r.pressure_error);
  f("fallbacks", r.fallbacks);
}

template <class F>
void checkpoint_fields(contact_statistics& c, F&& f) {
  f("particles", c.particles);
  f("contacts", c.contacts);
  f("non_rattlers", c.non_rattlers);
  f("rattlers", c.rattlers);
  f("non_rattler_contacts", c.non_rattler_contacts);
  f("z", c.z);
  f("z_nr", c.z_nr);
  f("is_rattler", c.is_rattler);
}

template <int Dim, class S, class F>
void checkpoint_fields(snapshot<Dim, S>& s, F&& f) {
  f("energy", s.energy);
  f("energy_per_particle", s.energy_per_particle);
  f("volume", s.volume);
  f("phi", s.phi);
  f("pressure", s.pressure);
  f("shear_stress", s.shear_stress);
  f("mu", s.mu);
  f("stress", s.stress);
  f("contacts", s.contacts);
}

template <int Dim, class S, class F>
void checkpoint_fields(relax_record<Dim, S>& r, F&& f) {
  f("step", r.step);
  f("gamma", r.gamma);
  f("relaxation", r.relaxation);
  f("observed", r.observed);
}

template <int Dim, class S, class F>
void checkpoint_fields(aqs_result<Dim, S>& r, F&& f) {
  f("status", r.status);
  f("steps", r.steps);
  f("force_evaluations", r.force_evaluations);
  f("fallbacks", r.fallbacks);
  f("max_force", r.max_force);
  f("last", r.last);
  f("gamma_stress", r.gamma_stress);
  f("gamma_isostatic", r.gamma_isostatic);
  f("absorbing_cycle", r.absorbing_cycle);
  f("cycles", r.cycles);
  f("last_cycle_displacement", r.last_cycle_displacement);
}

template <int Dim, class S, class F>
void checkpoint_fields(shear_state<Dim, S>& s, F&& f) {
  f("started", s.started);
  f("done", s.done);
  f("gamma0", s.gamma0);
  f("next", s.next);
  f("step", s.step);
  f("cycle", s.cycle);
  f("cycle_start", s.cycle_start);
  f("result", s.result);
}

template <class S, class F>
void checkpoint_fields(jamming_result<S>& r, F&& f) {
  f("status", r.status);
  f("phi_j", r.phi_j);
  f("phi_unjammed", r.phi_unjammed);
  f("phi_jammed", r.phi_jammed);
  f("energy_per_particle_jammed", r.energy_per_particle_jammed);
  f("minimizations", r.minimizations);
  f("force_evaluations", r.force_evaluations);
  f("failed_minimizations", r.failed_minimizations);
  f("fallbacks", r.fallbacks);
  f("first_failure", r.first_failure);
  f("first_failure_phi", r.first_failure_phi);
  f("first_failure_max_force", r.first_failure_max_force);
}

template <class S, class F>
void checkpoint_fields(jamming_state<S>& s, F&& f) {
  f("phase", s.phase);
  f("phi", s.phi);
  f("dphi", s.dphi);
  f("jammed", s.jammed);
  f("bracketed", s.bracketed);
  f("last_unjammed", s.last_unjammed);
  f("last_jammed", s.last_jammed);
  f("energy", s.energy);
  f("prev_phi", s.prev_phi);
  f("prev_energy", s.prev_energy);
  f("result", s.result);
}

template <class S, class F>
void checkpoint_fields(annealing_result<S>& r, F&& f) {
  f("cycles", r.cycles);
  f("absorbing_cycle", r.absorbing_cycle);
  f("energy_per_particle", r.energy_per_particle);
  f("unjammed", r.unjammed);
  f("force_evaluations", r.force_evaluations);
  f("fallbacks", r.fallbacks);
  f("jamming", r.jamming);
}

template <class S, class F>
void checkpoint_fields(compression_state<S>& s, F&& f) {
  f("started", s.started);
  f("done", s.done);
  f("phi0", s.phi0);
  f("steps", s.steps);
  f("force_evaluations", s.force_evaluations);
}

template <int Dim, class S, class F>
void checkpoint_fields(annealing_state<Dim, S>& s, F&& f) {
  f("stage", s.stage);
  f("compression", s.compression);
  f("shear", s.shear);
  f("search", s.search);
  f("result", s.result);
}

template <class F>
void checkpoint_fields(strain_series& s, F&& f) {
  f("gamma", s.gamma);
  f("phi", s.phi);
  f("pressure", s.pressure);
  f("shear_stress", s.shear_stress);
  f("mu", s.mu);
}

namespace detail {

template <class T, class F>
concept has_checkpoint_fields = requires(T& t, F f) { checkpoint_fields(t, f); };

template <class T>
concept eigen_dense = requires(const T& m) {
  m.rows();
  m.cols();
  m.data();
  T::RowsAtCompileTime;
};

template <class T>
concept is_scalar_vector = requires { typename T::value_type; } && std::is_same_v<T, std::vector<typename T::value_type>> &&
                           std::is_floating_point_v<typename T::value_type>;

/// Walks a value's fields under `prefix.name`, putting (Put = true) or getting each.
template <bool Put>
struct field_walker {
  std::conditional_t<Put, checkpoint&, const checkpoint&> cp;
  std::string prefix;

  template <class T>
  void operator()(const char* name, T& v) const {
    const std::string key = prefix + "." + name;
    if constexpr (has_checkpoint_fields<T, field_walker>) {
      checkpoint_fields(v, field_walker{cp, key});
    } else if constexpr (std::is_same_v<T, std::vector<bool>>) {
      if constexpr (Put) {
        std::string bits;
        for (const bool b : v) bits += b ? '1' : '0';
        cp.put(key, bits);
      } else {
        const std::string& bits = cp.raw(key);
        v.assign(bits.size(), false);
        for (std::size_t k = 0; k < bits.size(); ++k) v[k] = bits[k] == '1';
      }
    } else if constexpr (is_scalar_vector<T>) {
      if constexpr (Put) {
        cp.put_value(key + "_size", long(v.size()));
        cp.put_scalars(key, v.data(), v.size());
      } else {
        const long n = cp.template get<long>(key + "_size");
        if (n < 0 || n > (long(1) << 40)) throw_invalid("checkpoint '", cp.source(), "': ", key, " has ", n, " values");
        v = cp.template get_scalars<typename T::value_type>(key, std::size_t(n));
      }
    } else if constexpr (eigen_dense<T>) {
      using S = typename T::Scalar;
      if constexpr (Put) {
        cp.put_value(key + "_cols", long(v.cols()));
        cp.put_scalars(key, v.data(), std::size_t(v.size()));
      } else {
        const long cols = cp.template get<long>(key + "_cols");
        if (cols < 0 || cols > (long(1) << 31)) throw_invalid("checkpoint '", cp.source(), "': ", key, " has ", cols, " columns");
        if constexpr (T::ColsAtCompileTime == Eigen::Dynamic) v.resize(v.rows(), cols);
        else if (cols != T::ColsAtCompileTime) throw_invalid("checkpoint '", cp.source(), "': ", key, " has ", cols, " columns");
        const auto values = cp.template get_scalars<S>(key, std::size_t(v.rows()) * std::size_t(cols));
        std::copy(values.begin(), values.end(), v.data());
      }
    } else if constexpr (std::is_enum_v<T>) {
      using U = std::underlying_type_t<T>;
      if constexpr (Put) cp.put_value(key, long(U(v)));
      else v = T(U(cp.template get<long>(key)));
    } else {
      if constexpr (Put) cp.put_value(key, v);
      else v = cp.template get<T>(key);
    }
  }
};

}  // namespace detail

/// Puts every field of a protocol state or record (checkpoint_fields) under `prefix`.
template <class T>
void save_state(checkpoint& cp, const std::string& prefix, const T& value) {
  checkpoint_fields(const_cast<T&>(value), detail::field_walker<true>{cp, prefix});  // the put walker only reads
}

/// Reads back what save_state put under `prefix`; invalid_input naming a missing or bad value.
template <class T>
void load_state(const checkpoint& cp, const std::string& prefix, T& value) {
  checkpoint_fields(value, detail::field_walker<false>{cp, prefix});
}

/// Puts the scene's state and x under `prefix`: box lengths and strain, the positions, and the
/// neighbor list's last build where the list keeps one (verlet_list::last_build).
template <class Scene>
void save_scene(checkpoint& cp, const std::string& prefix, const Scene& scene, const typename Scene::positions_type& x) {
  const detail::field_walker<true> put{cp, prefix};
  auto lengths = scene.box().lengths();
  put("box_lengths", lengths);
  if constexpr (ShearableBoundary<typename Scene::boundary_type>) cp.put_value(prefix + ".box_strain", scene.box().strain());
  put("x", const_cast<typename Scene::positions_type&>(x));
  if constexpr (requires { scene.neighbors().last_build(); }) {
    auto b = scene.neighbors().last_build();
    cp.put_value(prefix + ".neighbors_valid", b.valid);
    if (b.valid) {
      put("neighbors_x", b.x);
      put("neighbors_lengths", b.lengths);
      cp.put_value(prefix + ".neighbors_strain", b.strain);
    }
  }
}

/// Restores what save_scene put into a scene made as the saving run made it (same record and
/// options: the caller checks that with checkpoint::require) and its x. Refuses positions for
/// another particle count.
template <class Scene>
void load_scene(const checkpoint& cp, const std::string& prefix, Scene& scene, typename Scene::positions_type& x) {
  using Box = typename Scene::boundary_type;
  using S = typename Scene::scalar_type;
  const detail::field_walker<false> get{cp, prefix};
  auto lengths = scene.box().lengths();
  get("box_lengths", lengths);
  if constexpr (ShearableBoundary<Box>) scene.box() = Box(lengths, cp.get<S>(prefix + ".box_strain"));
  else scene.box() = Box(lengths);
  const auto n = x.cols();
  get("x", x);
  if (x.cols() != n) detail::throw_invalid("checkpoint '", cp.source(), "' holds ", x.cols(), " particles; this run has ", n);
  if constexpr (requires { scene.neighbors().last_build(); }) {
    auto b = scene.neighbors().last_build();
    b.valid = cp.get<bool>(prefix + ".neighbors_valid");
    if (b.valid) {
      get("neighbors_x", b.x);
      get("neighbors_lengths", b.lengths);
      b.strain = cp.get<S>(prefix + ".neighbors_strain");
      if (b.x.cols() != n) detail::throw_invalid("checkpoint '", cp.source(), "': neighbor list of ", b.x.cols(), " particles, not ", n);
      scene.neighbors().restore(std::move(b));
    } else {
      scene.neighbors().invalidate();
    }
  }
}

/// When a hook writes: every `every_s` seconds of wall time since the last write (0: never by
/// time) or every `every_calls` hook calls (0: never by count), whichever comes first.
class checkpoint_schedule {
 public:
  checkpoint_schedule(double every_s = 0, long every_calls = 0) : m_every_s(every_s), m_every_calls(every_calls) {
    if (!(every_s >= 0)) detail::throw_invalid("checkpoint interval is ", every_s, " s; it must be >= 0");
    if (every_calls < 0) detail::throw_invalid("checkpoint interval is ", every_calls, " steps; it must be >= 0");
  }
  /// Counts a call; true when a checkpoint is due (then the schedule restarts).
  bool due() {
    ++m_calls;
    const auto now = clock::now();
    const bool by_calls = m_every_calls > 0 && m_calls >= m_every_calls;
    const bool by_time = m_every_s > 0 && std::chrono::duration<double>(now - m_last).count() >= m_every_s;
    if (!by_calls && !by_time) return false;
    m_calls = 0;
    m_last = now;
    return true;
  }

 private:
  using clock = std::chrono::steady_clock;
  double m_every_s;
  long m_every_calls;
  long m_calls = 0;
  clock::time_point m_last = clock::now();
};

}  // namespace jampack
