#pragma once
/// \file
/// The pair-potential concept. A potential is a tiny evaluator of V(r; D) for one pair at
/// distance r with contact distance D = (D_i + D_j)/2; the generic loop of the scene supplies
/// r and D, so a potential never sees per-particle data (HOOMD's evaluator shape).

#include <concepts>
#include <type_traits>

#include "../core/scalar.hpp"

namespace jampack {

/// Energy and radial force of one pair. `force_over_r` = -(1/r) dV/dr, so that the force on
/// particle i from j is `force_over_r * (r_i - r_j)`: positive for a repulsion.
template <class S>
struct pair_eval {
  S energy;
  S force_over_r;
};

/// A pair potential with finite range: what the scene's loops call. `evaluate(r, D)` is called
/// only for 0 < r < cutoff(D); the loop skips every pair beyond the cutoff before the square
/// root, so outside the range the potential is exactly zero. `name()` labels summaries. A
/// potential is plain data: trivially copyable, unless its scalar itself is not (quad).
template <class P>
concept PairPotential =
    (std::is_trivially_copyable_v<P> || !std::is_trivially_copyable_v<typename P::scalar_type>) &&
    RealScalar<typename P::scalar_type> &&
    requires(const P& p, typename P::scalar_type r, typename P::scalar_type d) {
      { p.evaluate(r, d) } -> std::same_as<pair_eval<typename P::scalar_type>>;
      { p.cutoff(d) } -> std::same_as<typename P::scalar_type>;
      { P::name() } -> std::convertible_to<const char*>;
    };

/// A pair potential that also gives V(r) alone and the pair stiffness d2V/dr2 (Hessians, linear
/// response, the tests' finite differences); both are 0 beyond the cutoff.
template <class P>
concept PairPotentialWithCurvature = PairPotential<P> && requires(const P& p, typename P::scalar_type r, typename P::scalar_type d) {
  { p.energy(r, d) } -> std::same_as<typename P::scalar_type>;
  { p.stiffness(r, d) } -> std::same_as<typename P::scalar_type>;
};

/// A potential whose range reaches beyond contact (a soft tail, an attraction) states where
/// contact is: `contact(D)`, the distance below which a pair counts as a contact for Z, Z_NR
/// and the rattlers. Contact potentials (harmonic, Hertzian, power law) need not: for them
/// contact is the cutoff D.
template <class P>
concept PairPotentialWithContact = PairPotential<P> && requires(const P& p, typename P::scalar_type d) {
  { p.contact(d) } -> std::same_as<typename P::scalar_type>;
};

/// The contact distance of a pair of contact distance D (see PairPotentialWithContact).
template <PairPotential P>
constexpr typename P::scalar_type contact_distance(const P& p, typename P::scalar_type d) noexcept {
  if constexpr (PairPotentialWithContact<P>) return p.contact(d);
  else return p.cutoff(d);
}

/// A pair potential that also evaluates a pair from r^2, 1/r and 1/D: `evaluate_rinv(r2, rinv,
/// inv_d)` returns what `evaluate(r, D)` returns, up to rounding. It is a template over the
/// arithmetic type, so the scene's loops spend one reciprocal square root per pair and no
/// division (1/D comes from a table), and the packed kernel runs the very same formula on SIMD
/// lanes (core/simd.hpp): the potential stays a few lines of physics. The formula may be
/// evaluated for pairs beyond the cutoff, whose results the loop discards, so it must not trap.
template <class P>
concept BatchedPairPotential = PairPotential<P> && requires(const P& p, typename P::scalar_type s) {
  { p.evaluate_rinv(s, s, s) } -> std::same_as<pair_eval<typename P::scalar_type>>;
};

}  // namespace jampack
