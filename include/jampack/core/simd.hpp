#pragma once
/// \file
/// Lanes of doubles for the packed pair kernel of the scene (scene.hpp, `detail::packed_pass`).
/// One backend per instruction set, fixed at compile time by the target flags:
///
///   - `lanes_avx512` (8 lanes) where `__AVX512F__` and `__AVX512VL__` are defined;
///   - `lanes_avx2` (4 lanes) where `__AVX2__` and `__FMA__` are defined;
///   - `lanes_scalar` (1 lane, plain double) everywhere, and whenever `JAMPACK_NO_SIMD` is defined.
///
/// `native_lanes` names the widest one available. A lane type `vec` carries the arithmetic the
/// potentials' batched formulas use (+ - * / with lanes or scalars, `sqrt`, `max`, and `pow`
/// from core/simd_math.hpp, which the backends' exponent split, rounding and 2^n scaling serve),
/// so a potential writes
/// its formula once as a template (potential/harmonic.hpp) and the kernel runs it on any backend.
/// The backends add what the kernel needs around it: a mask type, a full-precision reciprocal
/// square root, table look-ups by small integer tags, and the memory operations on the padded
/// position rows (x, y, z, w) of a packed list (neighbor/detail/packed_pairs.hpp) and on the
/// caller's force matrix: load W rows and transpose them into coordinates, and add or subtract
/// W forces one particle after the other (so that two lanes naming the same particle both land).
///
/// The `w` column of a position row is an integer bit pattern: a size class in the low byte, the
/// particle's force offset in the high 32 bits. It only ever moves through shuffles and integer
/// operations, never through floating-point arithmetic.

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "simd_math.hpp"

#if !defined(JAMPACK_NO_SIMD) && (defined(__AVX2__) || defined(__AVX512F__))
#include <immintrin.h>
#endif

namespace jampack::detail {

/// Reciprocal square root to full double precision, the portable way: one sqrt and one division,
/// each correctly rounded, so the result is within about 1 ulp of 1/sqrt(x).
inline double rsqrt_exact(double x) noexcept { return 1.0 / std::sqrt(x); }

// --------------------------------------------------------------------------------------------
/// One lane: plain double. The reference backend, and the portable fallback of the packed kernel.
struct lanes_scalar {
  static constexpr int width = 1;
  static constexpr const char* name() noexcept { return "scalar"; }
  using vec = double;
  using mask = bool;
  using tag = std::uint64_t;
  struct table {
    double v[8];
  };

  static table make_table(const double (&t)[8]) noexcept {
    table r;
    for (int k = 0; k < 8; ++k) r.v[k] = t[k];
    return r;
  }
  static vec lookup(const table& t, tag k) noexcept { return t.v[k & 7u]; }
  static tag scale_tag(tag t, std::uint64_t k) noexcept { return t * k; }
  static tag add_tags(tag a, tag b) noexcept { return a + b; }

  static vec zero() noexcept { return 0.0; }
  /// W consecutive doubles (aligned to the lanes' width in the SIMD backends).
  static vec load(const double* p) noexcept { return p[0]; }
  /// Entry slot[l] / 4 of a table with one double per row (slots are row offsets in doubles).
  static vec gather_rows(const double* t, const std::int32_t* slot) noexcept { return t[slot[0] >> 2]; }
  static vec fma(vec a, vec b, vec c) noexcept { return a * b + c; }
  static vec rsqrt(vec x) noexcept { return rsqrt_exact(x); }
  static mask less(vec a, vec b) noexcept { return a < b; }
  static mask greater_equal(vec a, vec b) noexcept { return a >= b; }
  // Selections by bit masks, not `m ? a : 0`: compilers turn the conditional into a branch on
  // the contact test (and move the division under it), which mispredicts for a third of the
  // pairs. The AND keeps a when m and gives +0 (or -0 for negative a: sums are unchanged).
  static vec select(mask m, vec a) noexcept {
    return std::bit_cast<double>(std::bit_cast<std::uint64_t>(a) & (std::uint64_t(0) - std::uint64_t(m)));
  }
  static vec blend(mask m, vec a, vec b) noexcept {
    const std::uint64_t k = std::uint64_t(0) - std::uint64_t(m);
    return std::bit_cast<double>((std::bit_cast<std::uint64_t>(a) & k) | (std::bit_cast<std::uint64_t>(b) & ~k));
  }
  static vec abs(vec a) noexcept { return std::fabs(a); }
  static int count(mask m) noexcept { return m ? 1 : 0; }
  static void store(vec a, double* out) noexcept { out[0] = a; }

  /// The rows at offsets slot[0..W) (in doubles: 4 times the row index) of a table of rows
  /// (x, y, z, w).
  static void load_rows(const double* rows, const std::int32_t* slot, vec& x, vec& y, vec& z, tag& w) noexcept {
    const double* p = rows + static_cast<std::ptrdiff_t>(slot[0]);
    x = p[0];
    y = p[1];
    z = p[2];
    w = std::bit_cast<std::uint64_t>(p[3]);
  }
  static void load_rows(const double* p, vec& x, vec& y, vec& z, tag& w) noexcept {
    x = p[0];
    y = p[1];
    z = p[2];
    w = std::bit_cast<std::uint64_t>(p[3]);
  }
  /// f[o_l .. o_l + Dim) -= (x, y, z)[l], lane after lane (so that two lanes naming one
  /// particle both land), o_l the force offset in the high half of tag lane l; `add_at` adds.
  template <int Dim>
  static void sub_at(double* f, tag w, vec x, vec y, vec z) noexcept {
    double* p = f + (w >> 32);
    p[0] -= x;
    p[1] -= y;
    if constexpr (Dim == 3) p[2] -= z;
  }
  template <int Dim>
  static void add_at(double* f, tag w, vec x, vec y, vec z) noexcept {
    double* p = f + (w >> 32);
    p[0] += x;
    p[1] += y;
    if constexpr (Dim == 3) p[2] += z;
  }
};

#if !defined(JAMPACK_NO_SIMD) && defined(__AVX2__) && defined(__FMA__)
// --------------------------------------------------------------------------------------------
/// Four lanes of AVX2 with FMA.
struct lanes_avx2 {
  static constexpr int width = 4;
  static constexpr const char* name() noexcept { return "avx2"; }
  struct vec {
    __m256d v;
    vec() = default;
    vec(__m256d a) noexcept : v(a) {}
    vec(double a) noexcept : v(_mm256_set1_pd(a)) {}
  };
  using mask = __m256d;  // all ones or all zeros per lane
  using tag = __m256i;   // 64-bit integers
  struct table {
    __m256 v;  // four doubles seen as eight floats, for the cross-lane vpermps
  };

  friend vec operator+(vec a, vec b) noexcept { return _mm256_add_pd(a.v, b.v); }
  friend vec operator-(vec a, vec b) noexcept { return _mm256_sub_pd(a.v, b.v); }
  friend vec operator*(vec a, vec b) noexcept { return _mm256_mul_pd(a.v, b.v); }
  friend vec operator/(vec a, vec b) noexcept { return _mm256_div_pd(a.v, b.v); }
  friend vec operator-(vec a) noexcept { return _mm256_xor_pd(a.v, _mm256_set1_pd(-0.0)); }
  friend vec sqrt(vec a) noexcept { return _mm256_sqrt_pd(a.v); }
  /// Lane-wise max; a NaN in `a` gives b.
  friend vec max(vec a, vec b) noexcept { return _mm256_max_pd(a.v, b.v); }

  /// Only the first four entries are used: tags index 0..3.
  static table make_table(const double (&t)[8]) noexcept { return {_mm256_castpd_ps(_mm256_loadu_pd(t))}; }
  static vec lookup(const table& t, tag k) noexcept {
    // double k occupies floats 2k and 2k+1: build the pair of float indices in each 64-bit lane
    // (k's high half holds a force offset: mask it off first)
    const __m256i k3 = _mm256_and_si256(k, _mm256_set1_epi64x(3));
    const __m256i lo = _mm256_add_epi64(k3, k3);
    const __m256i idx = _mm256_or_si256(lo, _mm256_slli_epi64(_mm256_add_epi64(lo, _mm256_set1_epi64x(1)), 32));
    return _mm256_castps_pd(_mm256_permutevar8x32_ps(t.v, idx));
  }
  static tag scale_tag(tag t, std::uint64_t k) noexcept {
    return _mm256_mul_epu32(t, _mm256_set1_epi64x(static_cast<long long>(k)));
  }
  static tag add_tags(tag a, tag b) noexcept { return _mm256_add_epi64(a, b); }

  static vec zero() noexcept { return _mm256_setzero_pd(); }
  static vec load(const double* p) noexcept { return _mm256_load_pd(p); }
  friend vec pow(vec x, vec y) noexcept { return lane_pow<lanes_avx2>(x, y); }
  /// m in [1, 2) and e with x = m 2^e, from the bits (normal positive x; finite garbage else).
  static vec split_exponent(vec x, vec& e) noexcept {
    const __m256i bits = _mm256_castpd_si256(x.v);
    const __m256d two52 = _mm256_set1_pd(0x1p52);  // e as a double: 2^52 + field, minus 2^52 + 1023
    e = _mm256_sub_pd(_mm256_castsi256_pd(_mm256_or_si256(_mm256_srli_epi64(bits, 52), _mm256_castpd_si256(two52))),
                      _mm256_set1_pd(0x1p52 + 1023));
    const __m256i mant = _mm256_and_si256(bits, _mm256_set1_epi64x(0x000FFFFFFFFFFFFF));
    return _mm256_castsi256_pd(_mm256_or_si256(mant, _mm256_set1_epi64x(0x3FF0000000000000)));
  }
  static vec round(vec a) noexcept { return _mm256_round_pd(a.v, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC); }
  /// p 2^n for integer-valued n, by adding n to the exponent field (p 2^n must stay normal).
  static vec scale2(vec p, vec n) noexcept {
    const __m256i k = _mm256_castpd_si256(_mm256_add_pd(n.v, _mm256_set1_pd(0x1.8p52)));  // n in the low bits
    return _mm256_castsi256_pd(_mm256_add_epi64(_mm256_castpd_si256(p.v), _mm256_slli_epi64(k, 52)));
  }
  static vec clamp(vec a, vec lo, vec hi) noexcept { return _mm256_min_pd(_mm256_max_pd(a.v, lo.v), hi.v); }
  static vec gather_rows(const double* t, const std::int32_t* slot) noexcept {
    return _mm256_i32gather_pd(t, _mm_loadu_si128(reinterpret_cast<const __m128i*>(slot)), 2);  // 4 row * 2 = 8 bytes a row
  }
  static vec fma(vec a, vec b, vec c) noexcept { return _mm256_fmadd_pd(a.v, b.v, c.v); }
  /// 1/sqrt(x) to full precision: the 12-bit single-precision estimate, two Newton steps
  /// y <- y (3 - x y^2) / 2 (about 46 bits), and a last step written on the residual
  /// e = 1 - (x y) y, y <- y + (y/2) e with a fused multiply-add, so that its own rounding errors
  /// stay below an ulp: the result is within 1 ulp of 1/sqrt(x) (checked against long double).
  /// Arguments are squared distances of listed pairs, far inside the float range.
  static vec rsqrt(vec x) noexcept {
    const __m256d half = _mm256_set1_pd(0.5), three_half = _mm256_set1_pd(1.5);
    __m256d y = _mm256_cvtps_pd(_mm_rsqrt_ps(_mm256_cvtpd_ps(x.v)));
    const __m256d hx = _mm256_mul_pd(half, x.v);
    y = _mm256_mul_pd(y, _mm256_fnmadd_pd(_mm256_mul_pd(hx, y), y, three_half));
    y = _mm256_mul_pd(y, _mm256_fnmadd_pd(_mm256_mul_pd(hx, y), y, three_half));
    const __m256d e = _mm256_fnmadd_pd(_mm256_mul_pd(x.v, y), y, _mm256_set1_pd(1.0));
    return _mm256_fmadd_pd(_mm256_mul_pd(half, y), e, y);
  }
  static mask less(vec a, vec b) noexcept { return _mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ); }
  static mask greater_equal(vec a, vec b) noexcept { return _mm256_cmp_pd(a.v, b.v, _CMP_GE_OQ); }
  static vec select(mask m, vec a) noexcept { return _mm256_and_pd(m, a.v); }
  static vec blend(mask m, vec a, vec b) noexcept { return _mm256_blendv_pd(b.v, a.v, m); }
  static vec abs(vec a) noexcept { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a.v); }
  static int count(mask m) noexcept { return __builtin_popcount(static_cast<unsigned>(_mm256_movemask_pd(m))); }
  static void store(vec a, double* out) noexcept { _mm256_storeu_pd(out, a.v); }

  // Rows r0..r3 as (x y z w): 128-bit halves go in by loads, (x y) of rows 0 and 2 in one
  // register and of rows 1 and 3 in another, so one unpack per coordinate finishes the transpose.
  static void transpose_in(const double* r0, const double* r1, const double* r2, const double* r3, vec& x, vec& y,
                           vec& z, tag& w) noexcept {
    const __m256d a = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_load_pd(r0)), _mm_load_pd(r2), 1);
    const __m256d b = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_load_pd(r1)), _mm_load_pd(r3), 1);
    const __m256d c = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_load_pd(r0 + 2)), _mm_load_pd(r2 + 2), 1);
    const __m256d d = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_load_pd(r1 + 2)), _mm_load_pd(r3 + 2), 1);
    x = _mm256_unpacklo_pd(a, b);
    y = _mm256_unpackhi_pd(a, b);
    z = _mm256_unpacklo_pd(c, d);
    w = _mm256_castpd_si256(_mm256_unpackhi_pd(c, d));
  }
  static void load_rows(const double* rows, const std::int32_t* slot, vec& x, vec& y, vec& z, tag& w) noexcept {
    transpose_in(rows + static_cast<std::ptrdiff_t>(slot[0]), rows + static_cast<std::ptrdiff_t>(slot[1]),
                 rows + static_cast<std::ptrdiff_t>(slot[2]), rows + static_cast<std::ptrdiff_t>(slot[3]), x, y,
                 z, w);
  }
  static void load_rows(const double* p, vec& x, vec& y, vec& z, tag& w) noexcept {
    transpose_in(p, p + 4, p + 8, p + 12, x, y, z, w);
  }
  // (x, y, z) lanes back into four rows (x y z 0).
  static void transpose_out(vec x, vec y, vec z, __m256d (&row)[4]) noexcept {
    const __m256d t0 = _mm256_unpacklo_pd(x.v, y.v);  // x0 y0 x2 y2
    const __m256d t1 = _mm256_unpackhi_pd(x.v, y.v);  // x1 y1 x3 y3
    const __m256d t2 = _mm256_unpacklo_pd(z.v, _mm256_setzero_pd());
    const __m256d t3 = _mm256_unpackhi_pd(z.v, _mm256_setzero_pd());
    row[0] = _mm256_permute2f128_pd(t0, t2, 0x20);
    row[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
    row[2] = _mm256_permute2f128_pd(t0, t2, 0x31);
    row[3] = _mm256_permute2f128_pd(t1, t3, 0x31);
  }
  // f[o .. o + Dim) += sign * row, as a 128-bit (x y) and a 64-bit (z) access
  template <int Dim, bool Add>
  static void update(double* p, __m256d r) noexcept {
    const __m128d xy = _mm256_castpd256_pd128(r);
    _mm_storeu_pd(p, Add ? _mm_add_pd(_mm_loadu_pd(p), xy) : _mm_sub_pd(_mm_loadu_pd(p), xy));
    if constexpr (Dim == 3) {
      const __m128d z = _mm256_extractf128_pd(r, 1);
      _mm_store_sd(p + 2, Add ? _mm_add_sd(_mm_load_sd(p + 2), z) : _mm_sub_sd(_mm_load_sd(p + 2), z));
    }
  }
  template <int Dim, bool Add>
  static void update_at(double* f, tag w, vec x, vec y, vec z) noexcept {
    alignas(32) std::uint32_t o[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(o), w);
    __m256d r[4];
    transpose_out(x, y, z, r);
    for (int l = 0; l < 4; ++l) update<Dim, Add>(f + o[2 * l + 1], r[l]);
  }
  template <int Dim>
  static void sub_at(double* f, tag w, vec x, vec y, vec z) noexcept {
    update_at<Dim, false>(f, w, x, y, z);
  }
  template <int Dim>
  static void add_at(double* f, tag w, vec x, vec y, vec z) noexcept {
    update_at<Dim, true>(f, w, x, y, z);
  }
};
#endif

#if !defined(JAMPACK_NO_SIMD) && defined(__AVX512F__) && defined(__AVX512VL__)
// GCC 12's AVX-512 intrinsics pass _mm512_undefined_pd() as the merge operand of their unmasked
// forms, which -Wmaybe-uninitialized then reports at every inlined use (a false positive,
// gone in GCC 13); silenced for these few functions only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
// --------------------------------------------------------------------------------------------
/// Eight lanes of AVX-512.
struct lanes_avx512 {
  static constexpr int width = 8;
  static constexpr const char* name() noexcept { return "avx512"; }
  struct vec {
    __m512d v;
    vec() = default;
    vec(__m512d a) noexcept : v(a) {}
    vec(double a) noexcept : v(_mm512_set1_pd(a)) {}
  };
  using mask = __mmask8;
  using tag = __m512i;
  struct table {
    __m512d v;
  };

  friend vec operator+(vec a, vec b) noexcept { return _mm512_add_pd(a.v, b.v); }
  friend vec operator-(vec a, vec b) noexcept { return _mm512_sub_pd(a.v, b.v); }
  friend vec operator*(vec a, vec b) noexcept { return _mm512_mul_pd(a.v, b.v); }
  friend vec operator/(vec a, vec b) noexcept { return _mm512_div_pd(a.v, b.v); }
  friend vec operator-(vec a) noexcept {
    return _mm512_castsi512_pd(_mm512_xor_si512(_mm512_castpd_si512(a.v), _mm512_set1_epi64(INT64_MIN)));
  }
  friend vec sqrt(vec a) noexcept { return _mm512_sqrt_pd(a.v); }
  /// Lane-wise max; a NaN in `a` gives b.
  friend vec max(vec a, vec b) noexcept { return _mm512_max_pd(a.v, b.v); }

  static table make_table(const double (&t)[8]) noexcept { return {_mm512_loadu_pd(t)}; }
  static vec lookup(const table& t, tag k) noexcept { return _mm512_permutexvar_pd(k, t.v); }
  static tag scale_tag(tag t, std::uint64_t k) noexcept {
    return _mm512_mul_epu32(t, _mm512_set1_epi64(static_cast<long long>(k)));
  }
  static tag add_tags(tag a, tag b) noexcept { return _mm512_add_epi64(a, b); }

  static vec zero() noexcept { return _mm512_setzero_pd(); }
  static vec load(const double* p) noexcept { return _mm512_load_pd(p); }
  friend vec pow(vec x, vec y) noexcept { return lane_pow<lanes_avx512>(x, y); }
  /// m in [1, 2) and e with x = m 2^e (vgetmantpd, vgetexppd: subnormals too).
  static vec split_exponent(vec x, vec& e) noexcept {
    e = _mm512_getexp_pd(x.v);
    return _mm512_getmant_pd(x.v, _MM_MANT_NORM_1_2, _MM_MANT_SIGN_zero);
  }
  static vec round(vec a) noexcept { return _mm512_roundscale_pd(a.v, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC); }
  /// p 2^n for integer-valued n (vscalefpd).
  static vec scale2(vec p, vec n) noexcept { return _mm512_scalef_pd(p.v, n.v); }
  static vec clamp(vec a, vec lo, vec hi) noexcept { return _mm512_min_pd(_mm512_max_pd(a.v, lo.v), hi.v); }
  static vec gather_rows(const double* t, const std::int32_t* slot) noexcept {
    return _mm512_i32gather_pd(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(slot)), t, 2);  // 4 row * 2 = 8 bytes a row
  }
  static vec fma(vec a, vec b, vec c) noexcept { return _mm512_fmadd_pd(a.v, b.v, c.v); }
  /// 1/sqrt(x) to full precision: the 14-bit estimate vrsqrt14pd, one Newton step
  /// y <- y (3 - x y^2) / 2 (about 28 bits), and a last step on the residual e = 1 - (x y) y,
  /// y <- y + (y/2) e, fused, whose own rounding stays below an ulp. Over 2e7 random arguments
  /// the result is correctly rounded in 88% of cases and never more than 1.23 ulp off
  /// (1/std::sqrt, two correct roundings, is correctly rounded in 77%).
  static vec rsqrt(vec x) noexcept {
    const __m512d half = _mm512_set1_pd(0.5);
    __m512d y = _mm512_rsqrt14_pd(x.v);
    y = _mm512_mul_pd(y, _mm512_fnmadd_pd(_mm512_mul_pd(_mm512_mul_pd(half, x.v), y), y, _mm512_set1_pd(1.5)));
    const __m512d e = _mm512_fnmadd_pd(_mm512_mul_pd(x.v, y), y, _mm512_set1_pd(1.0));
    return _mm512_fmadd_pd(_mm512_mul_pd(half, y), e, y);
  }
  static mask less(vec a, vec b) noexcept { return _mm512_cmp_pd_mask(a.v, b.v, _CMP_LT_OQ); }
  static mask greater_equal(vec a, vec b) noexcept { return _mm512_cmp_pd_mask(a.v, b.v, _CMP_GE_OQ); }
  static vec select(mask m, vec a) noexcept { return _mm512_maskz_mov_pd(m, a.v); }
  static vec blend(mask m, vec a, vec b) noexcept { return _mm512_mask_blend_pd(m, b.v, a.v); }
  static vec abs(vec a) noexcept {
    return _mm512_castsi512_pd(_mm512_and_si512(_mm512_castpd_si512(a.v), _mm512_set1_epi64(INT64_MAX)));
  }
  static int count(mask m) noexcept { return __builtin_popcount(static_cast<unsigned>(m)); }
  static void store(vec a, double* out) noexcept { _mm512_storeu_pd(out, a.v); }

  // Rows r[0..8) as (x y z w): rows l and l+4 share a register (256-bit halves, by loads); two
  // unpacks and one two-source permute per coordinate finish the transpose in lane order.
  static void transpose_in(const double* const (&r)[8], vec& x, vec& y, vec& z, tag& w) noexcept {
    const __m512d a = _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_load_pd(r[0])), _mm256_load_pd(r[4]), 1);
    const __m512d b = _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_load_pd(r[1])), _mm256_load_pd(r[5]), 1);
    const __m512d c = _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_load_pd(r[2])), _mm256_load_pd(r[6]), 1);
    const __m512d d = _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_load_pd(r[3])), _mm256_load_pd(r[7]), 1);
    const __m512d t0 = _mm512_unpacklo_pd(a, b);  // x0 x1 z0 z1 | x4 x5 z4 z5
    const __m512d t1 = _mm512_unpackhi_pd(a, b);  // y0 y1 w0 w1 | y4 y5 w4 w5
    const __m512d t2 = _mm512_unpacklo_pd(c, d);  // x2 x3 z2 z3 | x6 x7 z6 z7
    const __m512d t3 = _mm512_unpackhi_pd(c, d);  // y2 y3 w2 w3 | y6 y7 w6 w7
    const __m512i lo = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
    const __m512i hi = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
    x = _mm512_permutex2var_pd(t0, lo, t2);
    z = _mm512_permutex2var_pd(t0, hi, t2);
    y = _mm512_permutex2var_pd(t1, lo, t3);
    w = _mm512_castpd_si512(_mm512_permutex2var_pd(t1, hi, t3));
  }
  static void load_rows(const double* rows, const std::int32_t* slot, vec& x, vec& y, vec& z, tag& w) noexcept {
    const double* const r[8] = {rows + static_cast<std::ptrdiff_t>(slot[0]), rows + static_cast<std::ptrdiff_t>(slot[1]),
                                rows + static_cast<std::ptrdiff_t>(slot[2]), rows + static_cast<std::ptrdiff_t>(slot[3]),
                                rows + static_cast<std::ptrdiff_t>(slot[4]), rows + static_cast<std::ptrdiff_t>(slot[5]),
                                rows + static_cast<std::ptrdiff_t>(slot[6]), rows + static_cast<std::ptrdiff_t>(slot[7])};
    transpose_in(r, x, y, z, w);
  }
  static void load_rows(const double* p, vec& x, vec& y, vec& z, tag& w) noexcept {
    const double* const r[8] = {p, p + 4, p + 8, p + 12, p + 16, p + 20, p + 24, p + 28};
    transpose_in(r, x, y, z, w);
  }
  // (x, y, z) lanes back into rows (x y z *): the w column receives y values of other lanes,
  // which nobody reads. out[l] holds rows l (low half) and l + 4 (high half).
  static void transpose_out(vec x, vec y, vec z, __m512d (&out)[4]) noexcept {
    const __m512i lo = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
    const __m512i hi = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
    const __m512d t0 = _mm512_permutex2var_pd(x.v, lo, z.v);  // x0 x1 z0 z1 | x4 x5 z4 z5
    const __m512d t2 = _mm512_permutex2var_pd(x.v, hi, z.v);  // x2 x3 z2 z3 | x6 x7 z6 z7
    const __m512d y2 = _mm512_shuffle_f64x2(y.v, y.v, 0xB1);  // y2 y3 y0 y1 | y6 y7 y4 y5
    out[0] = _mm512_unpacklo_pd(t0, y.v);                     // x0 y0 z0 * | x4 y4 z4 *
    out[1] = _mm512_unpackhi_pd(t0, y.v);                     // x1 y1 z1 * | x5 y5 z5 *
    out[2] = _mm512_unpacklo_pd(t2, y2);                      // x2 y2 z2 * | x6 y6 z6 *
    out[3] = _mm512_unpackhi_pd(t2, y2);                      // x3 y3 z3 * | x7 y7 z7 *
  }
  // f[o .. o + Dim) +/-= the low Dim entries of r, by masked accesses (rows are Dim doubles)
  template <int Dim, bool Add>
  static void update(double* p, __m256d r) noexcept {
    constexpr __mmask8 m = Dim == 3 ? 0x7 : 0x3;
    const __m256d v = _mm256_maskz_loadu_pd(m, p);
    _mm256_mask_storeu_pd(p, m, Add ? _mm256_add_pd(v, r) : _mm256_sub_pd(v, r));
  }
  template <int Dim, bool Add>
  static void update_at(double* f, tag w, vec x, vec y, vec z) noexcept {
    alignas(64) std::uint32_t o[16];
    _mm512_store_si512(o, w);
    __m512d r[4];
    transpose_out(x, y, z, r);
    for (int l = 0; l < 4; ++l) {
      update<Dim, Add>(f + o[2 * l + 1], _mm512_castpd512_pd256(r[l]));
      update<Dim, Add>(f + o[2 * l + 9], _mm512_extractf64x4_pd(r[l], 1));
    }
  }
  /// f[o_l .. o_l + Dim) -= (x, y, z)[l], lane after lane (so that two lanes naming one
  /// particle both land), o_l the force offset in the high half of tag lane l; `add_at` adds.
  template <int Dim>
  static void sub_at(double* f, tag w, vec x, vec y, vec z) noexcept {
    update_at<Dim, false>(f, w, x, y, z);
  }
  template <int Dim>
  static void add_at(double* f, tag w, vec x, vec y, vec z) noexcept {
    update_at<Dim, true>(f, w, x, y, z);
  }
};
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#endif

#if !defined(JAMPACK_NO_SIMD) && defined(__AVX512F__) && defined(__AVX512VL__)
using native_lanes = lanes_avx512;
#elif !defined(JAMPACK_NO_SIMD) && defined(__AVX2__) && defined(__FMA__)
using native_lanes = lanes_avx2;
#else
using native_lanes = lanes_scalar;
#endif

/// `Size` sums kept lane by lane, compensated in blocks: each lane adds its terms plainly into a
/// partial sum and folds it into a lane-wise Neumaier total every `Block` terms, which is the
/// scheme of `blocked_sum` (core/compensated_sum.hpp) run in W lanes at once. `value()` folds the
/// W lane totals (sum and carry each) with a scalar Neumaier sum. The error bound is that of
/// blocked_sum: each plain block of at most `Block` terms loses O(Block eps) relative to its sum
/// of |terms|, the Neumaier totals O(eps).
template <class L, int Size, int Block = 32>
class lane_sums {
 public:
  using vec = typename L::vec;
  lane_sums() noexcept {
    for (int k = 0; k < Size; ++k) m_partial[k] = m_sum[k] = m_carry[k] = L::zero();
  }
  vec& operator[](int k) noexcept { return m_partial[k]; }
  /// Count one term per lane; fold when a block is full.
  void tick() noexcept {
    if (++m_count == Block) fold();
  }
  void fold() noexcept {
    for (int k = 0; k < Size; ++k) {
      const vec t = m_sum[k] + m_partial[k];
      const typename L::mask big = L::greater_equal(L::abs(m_sum[k]), L::abs(m_partial[k]));
      const vec a = L::blend(big, m_sum[k], m_partial[k]);
      const vec b = L::blend(big, m_partial[k], m_sum[k]);
      m_carry[k] = m_carry[k] + ((a - t) + b);
      m_sum[k] = t;
      m_partial[k] = L::zero();
    }
    m_count = 0;
  }
  template <class Out>
  void value(Out& out) noexcept {
    fold();
    for (int k = 0; k < Size; ++k) {
      double s[L::width], c[L::width];
      L::store(m_sum[k], s);
      L::store(m_carry[k], c);
      double sum = 0, carry = 0;
      auto add = [&](double v) {
        const double t = sum + v;
        carry += std::fabs(sum) >= std::fabs(v) ? (sum - t) + v : (v - t) + sum;
        sum = t;
      };
      for (int l = 0; l < L::width; ++l) add(s[l]);
      for (int l = 0; l < L::width; ++l) add(c[l]);
      out[k] = sum + carry;
    }
  }

 private:
  vec m_partial[Size];
  vec m_sum[Size];
  vec m_carry[Size];
  int m_count = 0;
};

}  // namespace jampack::detail
