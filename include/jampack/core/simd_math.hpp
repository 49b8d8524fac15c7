#pragma once
/// \file
/// x^y on SIMD lanes (core/simd.hpp), for the batched power-law potential: 2^(y log2 x) from
/// each backend's exponent split, rounding and scaling by 2^n, with polynomials whose error
/// stays below a tenth of an ulp. The lanes' `pow` forwards here; scalars keep std::pow.
///
/// Accuracy: log2 x and 2^r to about an ulp each, so x^y is within about (1 + 1.5 |y ln x|) ulp
/// of the exact power (the rounding of t = y log2 x is amplified by ln 2 |t|): about 1e-14
/// relative for the overlaps of jammed packings (|y ln x| < 40); tests/core/simd.test.cpp
/// checks (4 + 2 |y ln x|) ulp against long double.

#include <array>
#include <cstddef>

#include "config.hpp"

namespace jampack::detail {

/// sum_k c[k] x^k as two Horner chains in x^2 (even and odd coefficients), which halves the
/// latency of one chain: the pair kernel's columns are short of independent work.
template <class L, std::size_t N>
JAMPACK_ALWAYS_INLINE typename L::vec lane_polynomial(typename L::vec x, const std::array<double, N>& c) noexcept {
  using vec = typename L::vec;
  static_assert(N >= 2);
  const vec x2 = x * x;
  constexpr std::size_t last_even = (N - 1) / 2 * 2, last_odd = (N - 2) / 2 * 2 + 1;
  vec even(c[last_even]), odd(c[last_odd]);
  for (std::size_t k = last_even; k >= 2; k -= 2) even = L::fma(even, x2, vec(c[k - 2]));
  for (std::size_t k = last_odd; k >= 3; k -= 2) odd = L::fma(odd, x2, vec(c[k - 2]));
  return L::fma(odd, x, even);
}

/// log2 x for x > 0 (finite garbage elsewhere, never a trap); L provides `split_exponent`.
/// x = m 2^e with m in [1, 2), and log2 m = log2 c + (2 / ln 2) atanh(s), s = (m - c)/(m + c)
/// for c = sqrt(2) rounded (an identity for any c), |s| <= 0.1716: the atanh series as a
/// polynomial in z = s^2 of degree 7, interpolated at Chebyshev nodes of [0, 0.02944] (relative
/// error 1.4e-17 with the coefficients rounded to double).
template <class L>
JAMPACK_ALWAYS_INLINE typename L::vec lane_log2(typename L::vec x) noexcept {
  using vec = typename L::vec;
  constexpr double c = 1.4142135623730951, log2_c = 0.5000000000000001;
  constexpr std::array<double, 8> q = {2.8853900817779268,  0.9617966939259898,  0.5770780163455203,
                                       0.4121985858409005,  0.32059853491395984, 0.262334352504183,
                                       0.22091308423117678, 0.2136589569431927};
  vec e;
  const vec m = L::split_exponent(x, e);
  const vec s = (m - vec(c)) / (m + vec(c));
  return L::fma(s, lane_polynomial<L>(s * s, q), e + vec(log2_c));
}

/// 2^t, t clamped to [-1020, 1020] (the result stays a normal double; NaN gives 2^-1020):
/// t = n + r with n = round(t), r = t - n exact in [-1/2, 1/2], 2^r a polynomial of degree 11
/// interpolated at Chebyshev nodes (relative error 2e-17), and 2^n by the backend's scale2.
template <class L>
JAMPACK_ALWAYS_INLINE typename L::vec lane_exp2(typename L::vec t) noexcept {
  using vec = typename L::vec;
  constexpr std::array<double, 12> p = {1.0,
                                        0.6931471805599453,
                                        0.24022650695910158,
                                        0.055504108664821625,
                                        0.009618129107587256,
                                        0.001333355814640647,
                                        0.00015403530463724353,
                                        1.5252733841556773e-05,
                                        1.3215432535912375e-06,
                                        1.0178057087733941e-07,
                                        7.074194297288521e-09,
                                        4.4558179083360645e-10};
  t = L::clamp(t, vec(-1020.0), vec(1020.0));
  const vec n = L::round(t);
  return L::scale2(lane_polynomial<L>(t - n, p), n);
}

/// x^y for y > 0: 2^(y log2 x) where x > 0, exactly 0 where x <= 0 (the clamped overlap of a
/// pair at or beyond contact).
template <class L>
JAMPACK_ALWAYS_INLINE typename L::vec lane_pow(typename L::vec x, typename L::vec y) noexcept {
  const typename L::vec p = lane_exp2<L>(y * lane_log2<L>(x));
  return L::select(L::less(L::zero(), x), p);
}

}  // namespace jampack::detail
