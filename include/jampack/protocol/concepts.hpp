#pragma once
/// \file
/// The contracts of protocols: an *ensemble* says what is held fixed while a configuration
/// relaxes (it makes the objective and adds its own convergence criterion); an *observer* is
/// called after every step of a protocol with the step's record. Protocols check their arguments
/// with detail::relaxation_arguments, so a misuse fails at the first line of the protocol
/// with a message that names it.
///
/// Models: constant_volume, constant_pressure (protocol/ensemble.hpp); null_observer
/// (core/null_observer.hpp) and any callable observer(record, scene, x).

#include <concepts>
#include <type_traits>

#include "../core/null_observer.hpp"
#include "../minimize/concepts.hpp"
#include "../minimize/convergence.hpp"

namespace jampack {

/// What is held fixed during a relaxation: `objective(scene, x)` is the objective to minimize,
/// `convergence(conv)` the caller's policy with the ensemble's own criterion added.
template <class E, class Scene>
concept Ensemble = requires(const E& e, Scene& scene, typename Scene::positions_type& x, const max_force_below& conv) {
  { E::name() } -> std::convertible_to<const char*>;
  { e.objective(scene, x) } -> Objective;
  { e.convergence(conv) };
};

/// Called as observer(record, scene, x) after every step (scene and x as the protocol holds
/// them; an observer should not change them); null_observer costs nothing.
template <class Obs, class Record, class Scene>
concept Observer = is_null_observer_v<Obs> || std::invocable<Obs&, const Record&, Scene&, typename Scene::positions_type&>;

namespace detail {

/// The argument checks of every relaxing protocol, first line of its body: each names the
/// mistake and the fix (a swapped minimizer and policy, a policy that is not one, an ensemble
/// the scene cannot take). A class template, so that its assertions fire as the protocol's body
/// is read, before any error its misuse would cause further down.
template <class Scene, class M, class Conv, class E>
struct relaxation_arguments {
  static_assert(Minimizer<std::remove_cvref_t<M>>,
                "the minimizer argument is not a minimizer: pass fire, fire2 or conjugate_gradient, in the order "
                "(scene, x, minimizer, convergence policy, ...)");
  static_assert(ConvergencePolicy<std::remove_cvref_t<Conv>, detail::objective_archetype<typename Scene::scalar_type>>,
                "the convergence argument is not a convergence policy: pass e.g. max_force_below{1e-14}, in the "
                "order (scene, x, minimizer, convergence policy, ...)");
  static_assert(Ensemble<std::remove_cvref_t<E>, Scene>,
                "the ensemble argument is not an ensemble for this scene: pass constant_volume{} or "
                "constant_pressure<S>{P} (constant pressure needs a boundary whose volume can change)");
  static constexpr void check() noexcept {}
};


}  // namespace detail

}  // namespace jampack
