#pragma once
/// \file
/// jampack's random numbers: SplitMix64-seeded xoshiro256**, with its own uniform and normal
/// transforms, so that a seed gives the same configuration with every compiler and standard
/// library (std::uniform_real_distribution is not specified bit for bit).

#include <cmath>
#include <cstdint>

namespace jampack {

/// xoshiro256** (Blackman and Vigna 2018), seeded through SplitMix64.
class rng {
 public:
  explicit rng(std::uint64_t seed = 1) noexcept {
    std::uint64_t z = seed;
    for (auto& s : m_s) s = splitmix(z);
  }
  std::uint64_t next() noexcept {
    const std::uint64_t result = rotl(m_s[1] * 5, 7) * 9;
    const std::uint64_t t = m_s[1] << 17;
    m_s[2] ^= m_s[0];
    m_s[3] ^= m_s[1];
    m_s[1] ^= m_s[2];
    m_s[0] ^= m_s[3];
    m_s[2] ^= t;
    m_s[3] = rotl(m_s[3], 45);
    return result;
  }
  /// Uniform double in [0, 1) with 53 random bits.
  double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform integer in [0, n), by Lemire's multiply-shift (bias below 2^-64 n).
  std::uint64_t below(std::uint64_t n) noexcept {
    __extension__ using u128 = unsigned __int128;
    return static_cast<std::uint64_t>((static_cast<u128>(next()) * n) >> 64);
  }
  /// Standard normal deviate (Box-Muller; no cached second value, so the stream stays simple).
  double normal() noexcept {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) noexcept { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix(std::uint64_t& z) noexcept {
    std::uint64_t r = (z += 0x9e3779b97f4a7c15ULL);
    r = (r ^ (r >> 30)) * 0xbf58476d1ce4e5b9ULL;
    r = (r ^ (r >> 27)) * 0x94d049bb133111ebULL;
    return r ^ (r >> 31);
  }
  std::uint64_t m_s[4];
};

}  // namespace jampack
