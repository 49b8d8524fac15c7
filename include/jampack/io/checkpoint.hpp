#pragma once
/// \file
/// Checkpoint files: an ordered list of named values that a long run writes at intervals and a
/// later run reads to continue bit for bit. Scalars are written as hexadecimal floating point
/// (std::hexfloat: every bit, read back by strtod/strtold), other scalar types as their raw
/// bytes, so nothing is lost to a decimal rounding.
///
/// Layout (text, line oriented, every value length-prefixed so it may hold anything):
///
///     jampack-checkpoint <format version>
///     <key> <byte count>
///     <value bytes>
///     ...
///     checksum <FNV-1a 64 of every byte above, 16 hex digits>
///
/// A file that lacks its checksum line (cut short) or whose checksum does not match (changed
/// or damaged) is refused; so is another format version. Written atomically (atomic_file), so
/// a run killed while writing leaves the previous checkpoint in place.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <ios>
#include <iterator>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "../core/atomic_file.hpp"
#include "../core/error.hpp"
#include "../core/scalar.hpp"
#include "detail/text.hpp"

namespace jampack {

/// The format version this jampack writes and reads.
inline constexpr int checkpoint_format_version = 1;

namespace detail {

inline std::uint64_t fnv1a(std::string_view bytes) noexcept {
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

inline std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

/// One scalar as text that reads back to the same bits: hexfloat for float, double and long
/// double, the object's bytes in hex for any other trivially copyable scalar, max_digits10
/// decimal digits for a class scalar (quad: 36, which read back to the same 128 bits).
template <class S>
std::string exact_text(S v) {
  if constexpr (std::is_floating_point_v<S>) {
    std::ostringstream o;
    o << std::hexfloat << v;
    return o.str();
  } else if constexpr (!std::is_trivially_copyable_v<S>) {  // a class scalar (quad): max_digits10 round-trips
    return "dec:" + format_scalar(v);
  } else {
    unsigned char bytes[sizeof(S)];
    std::memcpy(bytes, &v, sizeof(S));
    std::string out = "raw:";
    for (const unsigned char b : bytes) {
      const char digits[] = "0123456789abcdef";
      out += digits[b >> 4];
      out += digits[b & 15];
    }
    return out;
  }
}

/// exact_text read back; false if `text` is not such a value.
template <class S>
bool parse_exact(const std::string& text, S& v) {
  if constexpr (std::is_floating_point_v<S>) {
    if (text.empty()) return false;
    char* end = nullptr;
    if constexpr (std::is_same_v<S, float>) v = std::strtof(text.c_str(), &end);
    else if constexpr (std::is_same_v<S, double>) v = std::strtod(text.c_str(), &end);
    else v = std::strtold(text.c_str(), &end);
    return end == text.c_str() + text.size();
  } else if constexpr (!std::is_trivially_copyable_v<S>) {
    return text.compare(0, 4, "dec:") == 0 && parse_scalar(text.substr(4), v);
  } else {
    if (text.size() != 4 + 2 * sizeof(S) || text.compare(0, 4, "raw:") != 0) return false;
    unsigned char bytes[sizeof(S)];
    for (std::size_t k = 0; k < sizeof(S); ++k) {
      unsigned int b = 0;
      if (std::sscanf(text.c_str() + 4 + 2 * k, "%2x", &b) != 1) return false;
      bytes[k] = static_cast<unsigned char>(b);
    }
    std::memcpy(&v, bytes, sizeof(S));
    return true;
  }
}

}  // namespace detail

/// The named values of a checkpoint, in the order they were put. Keys are single words; a
/// value is any byte string. put_* overwrite a key that is already there.
class checkpoint {
 public:
  /// A value as it is.
  void put(const std::string& key, std::string value) {
    if (key.empty() || key.find_first_of(" \n") != std::string::npos)
      detail::throw_invalid("checkpoint key '", key, "' must be one word");
    for (auto& [k, v] : m_entries)
      if (k == key) {
        v = std::move(value);
        return;
      }
    m_entries.emplace_back(key, std::move(value));
  }
  /// An integer or bool in decimal, a scalar to the bit (detail::exact_text).
  template <class T>
    requires std::is_arithmetic_v<T> || std::is_trivially_copyable_v<T> || RealScalar<T>
  void put_value(const std::string& key, T v) {
    if constexpr (std::is_same_v<T, bool>) put(key, v ? "1" : "0");
    else if constexpr (std::is_integral_v<T>) put(key, std::to_string(v));
    else put(key, detail::exact_text(v));
  }
  /// n scalars to the bit, space separated (positions: Dim N values column by column).
  template <class S>
  void put_scalars(const std::string& key, const S* p, std::size_t n) {
    std::string out;
    for (std::size_t k = 0; k < n; ++k) {
      if (k) out += ' ';
      out += detail::exact_text(p[k]);
    }
    put(key, std::move(out));
  }

  bool has(const std::string& key) const noexcept {
    for (const auto& e : m_entries)
      if (e.first == key) return true;
    return false;
  }
  /// The value of key; invalid_input naming the key and the file if it is not there.
  const std::string& raw(const std::string& key) const {
    for (const auto& e : m_entries)
      if (e.first == key) return e.second;
    detail::throw_invalid("checkpoint '", m_source, "' has no value '", key, "'");
  }
  /// A value put by put_value, read back as T; invalid_input if it does not read as one.
  template <class T>
  T get(const std::string& key) const {
    const std::string& text = raw(key);
    T v{};
    bool ok;
    if constexpr (std::is_same_v<T, bool>) {
      ok = text == "0" || text == "1";
      v = text == "1";
    } else if constexpr (std::is_integral_v<T>) {
      std::istringstream in(text);
      ok = static_cast<bool>(in >> v) && in.peek() == std::char_traits<char>::eof();
    } else {
      ok = detail::parse_exact(text, v);
    }
    if (!ok) bad_value(key, text);
    return v;
  }
  /// Scalars put by put_scalars; exactly `n` of them, else invalid_input.
  template <class S>
  std::vector<S> get_scalars(const std::string& key, std::size_t n) const {
    std::vector<S> out;
    const std::string& text = raw(key);
    out.reserve(std::min(n, text.size() / 2 + 1));  // a value takes at least 2 bytes: n from a bad file allocates nothing
    std::istringstream in(text);
    std::string word;
    std::size_t count = 0;
    while (in >> word) {
      S v{};
      if (!detail::parse_exact(word, v)) bad_value(key, word);
      if (++count <= n) out.push_back(v);
    }
    if (count != n) detail::throw_invalid("checkpoint '", m_source, "' holds ", count, " values of '", key, "', not ", n);
    return out;
  }

  /// Every (key, expected value) must be in the checkpoint with that value: else invalid_input
  /// naming the first that differs, as found and as expected ("checkpoint 'f' is for N = 64;
  /// this run has N = 128").
  void require(const std::vector<std::pair<std::string, std::string>>& expected) const {
    for (const auto& [key, value] : expected) {
      if (!has(key)) detail::throw_invalid("checkpoint '", m_source, "' does not record ", key, "; this run has ", key, " = ", value);
      if (raw(key) != value)
        detail::throw_invalid("checkpoint '", m_source, "' is for ", key, " = ", raw(key), "; this run has ", key, " = ", value);
    }
  }

  /// The file's text, checksum line included.
  std::string text() const {
    std::string out = "jampack-checkpoint " + std::to_string(checkpoint_format_version) + "\n";
    for (const auto& [k, v] : m_entries) out += k + " " + std::to_string(v.size()) + "\n" + v + "\n";
    return out + "checksum " + detail::hex64(detail::fnv1a(out)) + "\n";
  }

  /// Reads text(); `source` names the file in messages. Refuses another format version, a
  /// missing or wrong checksum (truncated, damaged) and malformed entries, with invalid_input.
  static checkpoint parse(std::string_view text, const std::string& source) {
    checkpoint cp;
    cp.m_source = source;
    const std::string_view magic = "jampack-checkpoint ";
    if (text.substr(0, magic.size()) != magic) detail::throw_invalid("'", source, "' is not a jampack checkpoint");
    const auto eol = text.find('\n');
    const std::string version(text.substr(magic.size(), eol == std::string_view::npos ? 8 : eol - magic.size()));
    if (version != std::to_string(checkpoint_format_version))
      detail::throw_invalid("checkpoint '", source, "' has format version ", version.substr(0, 8), "; this jampack reads version ",
                            checkpoint_format_version);
    const std::string_view tag = "checksum ";
    const std::size_t line = text.size() >= tag.size() + 17 ? text.size() - tag.size() - 17 : std::string_view::npos;
    if (line == std::string_view::npos || text.back() != '\n' || text.substr(line, tag.size()) != tag ||
        (line > 0 && text[line - 1] != '\n'))
      detail::throw_invalid("checkpoint '", source, "' is truncated (no checksum line at its end)");
    const std::string_view body = text.substr(0, line);
    if (std::string(text.substr(line + tag.size(), 16)) != detail::hex64(detail::fnv1a(body)))
      detail::throw_invalid("checkpoint '", source, "' is corrupt: its checksum does not match its contents");
    std::size_t at = eol + 1;
    while (at < body.size()) {
      const auto nl = body.find('\n', at);
      const auto sp = body.find(' ', at);
      if (nl == std::string_view::npos || sp == std::string_view::npos || sp > nl) cp.malformed(at);
      const std::string key(body.substr(at, sp - at));
      const std::string count(body.substr(sp + 1, nl - sp - 1));
      char* end = nullptr;
      const unsigned long long n = std::strtoull(count.c_str(), &end, 10);
      if (count.empty() || end != count.c_str() + count.size() || n >= body.size() - nl - 1 || body[nl + 1 + n] != '\n')
        cp.malformed(at);
      cp.put(key, std::string(body.substr(nl + 1, n)));
      at = nl + 2 + n;
    }
    return cp;
  }

  const std::string& source() const noexcept { return m_source; }
  /// The keys, in order.
  std::vector<std::string> keys() const {
    std::vector<std::string> out;
    for (const auto& e : m_entries) out.push_back(e.first);
    return out;
  }

 private:
  [[noreturn]] void bad_value(const std::string& key, const std::string& text) const {
    detail::throw_invalid("checkpoint '", m_source, "': value '", key, "' is '", text.substr(0, 40), "', which does not read back");
  }
  [[noreturn]] void malformed(std::size_t at) const {
    detail::throw_invalid("checkpoint '", m_source, "' is malformed at byte ", at);
  }
  std::vector<std::pair<std::string, std::string>> m_entries;
  std::string m_source = "(text)";
};

/// Writes cp to path atomically: the file is the previous checkpoint or this one, never a mix.
inline void write_checkpoint(const std::string& path, const checkpoint& cp) {
  atomic_file f(path);
  f.stream() << cp.text();
  f.commit();
}

/// Reads and checks a checkpoint file (checkpoint::parse); invalid_input if it cannot be read.
inline checkpoint read_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) detail::throw_invalid("cannot read checkpoint '", path, "'");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return checkpoint::parse(text, path);
}

}  // namespace jampack
