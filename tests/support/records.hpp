#pragma once
// Shared fixtures for the file-format tests: configuration records with hard-to-print values,
// bit-level comparison of scalars, and scratch files that clean up after themselves.

#include <doctest/doctest.h>

#include "scalars.hpp"
#include <jampack/jampack.hpp>

#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace jt {

using namespace jampack;

/// Bytes that carry the value of S: all of a double, the 80 significant bits of an x87 long
/// double (its padding bytes are garbage and must not be compared).
template <class S>
constexpr std::size_t value_bytes() {
  if constexpr (std::is_same_v<S, long double> && std::numeric_limits<long double>::digits == 64) return 10;
  else return sizeof(S);
}

/// Bit-for-bit equality of two scalars (so -0 differs from 0, as it does on disk).
template <class S>
bool same_bits(const S& a, const S& b) {
  return std::memcmp(&a, &b, value_bytes<S>()) == 0;
}

template <class S>
bool same_bits(const std::vector<S>& a, const std::vector<S>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_bits(a[i], b[i])) return false;
  return true;
}

/// Every field of two records, bit for bit.
template <class S>
void check_same_record(const configuration_record<S>& a, const configuration_record<S>& b) {
  CHECK(a.dim == b.dim);
  for (std::size_t k = 0; k < 3; ++k) {
    CAPTURE(k);
    CHECK(same_bits(a.lengths[k], b.lengths[k]));
  }
  CHECK(same_bits(a.tilt, b.tilt));
  CHECK(same_bits(a.strain, b.strain));
  CHECK(a.size() == b.size());
  CHECK(same_bits(a.coords, b.coords));
  CHECK(same_bits(a.diameters, b.diameters));
  CHECK(a.types == b.types);
  CHECK(a.sizes_label == b.sizes_label);
}

enum class record_sizes { mono, bd, pd };

/// A record of N particles in a sheared box whose lengths, tilt, strain, coordinates and
/// diameters use every bit of S, plus coordinates that are hard to print and parse: -0,
/// the smallest subnormal, the smallest normal, one ulp off 1 either way, and large values.
template <int Dim, class S>
configuration_record<S> hard_record(record_sizes kind, index_type n, S strain, std::uint64_t seed) {
  rng gen(seed);
  vector_t<Dim, S> l;
  for (int k = 0; k < Dim; ++k) l[k] = S(7) + S(3) * S(gen.uniform()) + S(gen.uniform()) * std::numeric_limits<S>::epsilon();
  const lees_edwards_box<Dim, S> box(l, strain);
  positions_t<Dim, S> x(Dim, n);
  for (index_type i = 0; i < n; ++i)
    for (int k = 0; k < Dim; ++k) {  // two draws: the low bits of a long double are random too
      S u = S(gen.uniform()) + S(gen.uniform()) * S(0x1p-53);
      if constexpr (std::numeric_limits<S>::digits > 106) u += S(gen.uniform()) * S(0x1p-106);  // and quad's
      x(k, i) = u * l[k] * S(1.2) - S(0.1) * l[k];
    }
  using lim = std::numeric_limits<S>;
  const S special[] = {-S(0), lim::denorm_min(), -lim::min(), jt::nextafter(S(1), S(2)), jt::nextafter(S(1), S(0)),
                       S(-12345.678901234567890123L), S(1e30L) / S(3)};
  int s = 0;
  for (index_type i = 0; i < n && s < 7; ++i)
    for (int k = 0; k < Dim && s < 7; ++k, ++s) x(k, i) = special[s];
  configuration_record<S> r;
  if (kind == record_sizes::mono) {
    r = make_record(box, monodisperse<S>{}, x);
  } else if (kind == record_sizes::bd) {
    std::vector<std::uint8_t> t(static_cast<std::size_t>(n));
    for (auto& ti : t) ti = static_cast<std::uint8_t>(gen.below(2));
    t[0] = 0;
    t[1] = 1;
    r = make_record(box, bidisperse<S>(std::move(t), S(1), S(7) / S(5)), x);
  } else {
    std::vector<S> d(static_cast<std::size_t>(n));
    for (auto& di : d) di = S(0.725) + S(gen.uniform()) * S(0.886) + S(gen.uniform()) * S(0x1p-60);
    r = make_record(box, polydisperse<S>(std::move(d)), x);
  }
  return r;
}

/// A fresh scratch directory, removed with everything in it at the end of the scope.
class scratch_dir {
 public:
  scratch_dir() {
    static std::atomic<int> counter{0};
    m_path = std::filesystem::temp_directory_path() /
             ("jampack-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(m_path);
    std::filesystem::create_directories(m_path);
  }
  ~scratch_dir() {
    std::error_code ec;
    std::filesystem::remove_all(m_path, ec);
  }
  scratch_dir(const scratch_dir&) = delete;
  scratch_dir& operator=(const scratch_dir&) = delete;
  const std::filesystem::path& path() const noexcept { return m_path; }
  std::string file(const std::string& name) const { return (m_path / name).string(); }
  /// Names of everything in the directory.
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(m_path)) out.push_back(e.path().filename().string());
    return out;
  }

 private:
  std::filesystem::path m_path;
};

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// Offset of the first character of the last whitespace-separated token of the text's last
/// non-empty line: a file cut anywhere before it is missing a whole value.
inline std::size_t last_token_start(const std::string& text) {
  std::size_t end = text.find_last_not_of(" \t\r\n");
  const std::size_t start = text.find_last_of(" \t\n", end);
  return start == std::string::npos ? 0 : start + 1;
}

}  // namespace jt
