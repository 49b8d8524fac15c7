#pragma once
/// \file
/// Pair collision time of two hard spheres in free flight whose contact distance may grow
/// (Lubachevsky-Stillinger), and the collision rule.
///
/// With r = r_i - r_j and v = v_i - v_j at the present time, and the contact distance
/// sigma(tau) = sigma + a tau (a = d sigma / dt >= 0), contact is the smallest tau >= 0 with
///   |r + v tau|^2 = (sigma + a tau)^2  <=>  A tau^2 + 2 B tau + C = 0,
///   A = v.v - a^2,   B = r.v - sigma a,   C = r.r - sigma^2.
/// B < 0 means the gap shrinks. The root is written tau = C / (-B + sqrt(B^2 - A C)), which has
/// no cancellation for every case that has a root (the other form, (-B - sqrt)/A, loses all
/// digits when A C << B^2, i.e. for nearby pairs and for grazing ones).

#include <cmath>
#include <limits>

namespace jampack {

/// Time to contact, +inf if the pair never touches.
///  - C > 0 (apart): a root exists when the gap shrinks and the discriminant is >= 0 (A > 0), or
///    always when A <= 0 (growth outruns the relative speed; the smaller sphere is caught).
///  - C <= 0 (in contact, or overlapping by round-off): 0 if approaching (B < 0: collide now, so
///    an overlap never deepens); if separating, the pair meets again only when growth outruns
///    it (A < 0), after tau = -2B / A.
template <class S>
constexpr S collision_time(S b, S v2, S c, S sigma, S a) noexcept {
  const S inf = std::numeric_limits<S>::infinity();
  const S A = v2 - a * a;
  const S B = b - sigma * a;
  if (c <= S(0)) {
    if (B < S(0)) return S(0);
    return A < S(0) ? S(-2) * B / A : inf;
  }
  if (A > S(0)) {
    if (B >= S(0)) return inf;
    const S disc = B * B - A * c;
    if (disc < S(0)) return inf;  // they miss
    using std::sqrt;
    return c / (-B + sqrt(disc));
  }
  using std::sqrt;
  return c / (-B + sqrt(B * B - A * c));  // A <= 0 < C: disc >= B^2, denominator > 0
}

/// A lower bound on collision_time(b, v2, c, sigma, a) without its square root, written without
/// branches (every case computed, the answer selected) so that a loop over many pairs
/// vectorizes (a square root would not: it may set errno; nor would arithmetic inside `?:`,
/// which the compiler may not speculate). Exact where collision_time needs no root (+inf for
/// a pair that misses or recedes, the contact cases); for an approaching pair apart,
/// sqrt(disc) <= -B gives tau >= C / (-2B), lowered by 1e-10 relative so that rounding cannot
/// lift it above the exact time; 0 when growth outruns the pair (A <= 0 < C). The EDMD
/// computes the exact time only for the pairs whose bound beats its best so far.
template <class S>
constexpr S collision_time_lower_bound(S b, S v2, S c, S sigma, S a) noexcept {
  const S inf = std::numeric_limits<S>::infinity();
  const S A = v2 - a * a;
  const S B = b - sigma * a;
  const S disc = B * B - A * c;
  const S again = S(-2) * B / A;
  const S approach = c / (S(-2) * B) * S(1 - 1e-10);
  // one select at a time (the compiler if-converts these; nested or && / || ones it does not)
  S touching = A < S(0) ? again : inf;
  touching = B < S(0) ? S(0) : touching;
  S apart = B >= S(0) ? inf : approach;
  apart = disc < S(0) ? inf : apart;
  apart = A > S(0) ? apart : S(0);
  return c <= S(0) ? touching : apart;
}

/// The same from vectors: r = r_i - r_j (minimum image), v = v_i - v_j.
template <class V, class S>
S collision_time(const V& r, const V& v, S sigma, S a = S(0)) noexcept {
  return collision_time<S>(r.dot(v), v.squaredNorm(), r.squaredNorm() - sigma * sigma, sigma, a);
}

/// Elastic collision of equal masses (m = 1) at contact, n = r / |r|, in the frame where the
/// contact distance grows at a: the normal relative velocity with respect to the receding
/// contact, u = v.n - a, is reversed (u -> -u), the tangential parts are kept. Returns the
/// impulse magnitude q = a - v.n >= 0 (for an approaching pair): v_i += q n, v_j -= q n. The
/// collision virial r_ij . dp_i = sigma q enters the pressure.
template <class V, class S>
S collide(const V& r, V& vi, V& vj, S sigma, S a = S(0)) noexcept {
  const V n = r / sigma;
  const S q = a - (vi - vj).dot(n);
  vi += q * n;
  vj -= q * n;
  return q;
}

}  // namespace jampack
