#pragma once
/// \file
/// Compensated (Neumaier) summation. Energies are sums of many positive terms and stresses sums
/// of terms of both signs that cancel to a small remainder (sigma_xz of an isotropic packing);
/// plain summation loses log2(N) bits or more. `blocked_sum` adds terms plainly into a short
/// partial sum and folds it into a Neumaier total every `block` terms: the error of a block of
/// 32 terms is tiny, and the compensation costs a few flops per 32 pairs instead of per pair.

#include <array>
#include <cmath>

namespace jampack {

/// Neumaier's improved Kahan-Babuska sum: exact to O(eps) relative to sum |terms|, not |sum|.
template <class S>
struct neumaier_sum {
  S sum{0};
  S carry{0};
  void add(S v) noexcept {
    using std::abs;
    const S t = sum + v;
    if (abs(sum) >= abs(v)) carry += (sum - t) + v;
    else carry += (v - t) + sum;
    sum = t;
  }
  S value() const noexcept { return sum + carry; }
};

/// `Size` independent running sums, compensated in blocks of `Block` terms.
template <class S, int Size, int Block = 32>
class blocked_sum {
 public:
  void add(const std::array<S, Size>& v) noexcept {
    for (int k = 0; k < Size; ++k) m_partial[k] += v[k];
    if (++m_count == Block) fold();
  }
  void add(int k, S v) noexcept { m_partial[k] += v; }
  /// Count one term (for `add(k, v)` users) and fold when a block is full.
  void tick() noexcept {
    if (++m_count == Block) fold();
  }
  std::array<S, Size> value() noexcept {
    fold();
    std::array<S, Size> out;
    for (int k = 0; k < Size; ++k) out[k] = m_total[k].value();
    return out;
  }

 private:
  void fold() noexcept {
    for (int k = 0; k < Size; ++k) {
      m_total[k].add(m_partial[k]);
      m_partial[k] = S(0);
    }
    m_count = 0;
  }
  std::array<S, Size> m_partial{};
  std::array<neumaier_sum<S>, Size> m_total{};
  int m_count = 0;
};

}  // namespace jampack
