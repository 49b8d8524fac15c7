#pragma once
/// \file
/// Text helpers for the file formats: exact scalar printing and parsing, all-or-nothing file
/// output (a temporary file renamed into place, so a failed write leaves nothing behind), and a
/// bounded line reader, so that no input (a 10 GB file of garbage, a header declaring 10^12
/// atoms, an endless stream) makes a reader allocate or read more than the file can justify.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <istream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "../../core/atomic_file.hpp"
#include "../../core/error.hpp"

namespace jampack::detail {

/// Shortest-safe decimal: max_digits10 significant digits read back to the same bits.
template <class S>
std::string format_scalar(S v) {
  std::ostringstream out;
  out.precision(std::numeric_limits<S>::max_digits10);
  out << v;
  return out.str();
}

/// Parses a whole token as S; false if it is not a number or has trailing characters.
template <class S>
bool parse_scalar(const std::string& token, S& out) {
  if (token.empty()) return false;
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  if constexpr (std::is_same_v<S, float>) out = std::strtof(begin, &end);
  else if constexpr (std::is_same_v<S, double>) out = std::strtod(begin, &end);
  else if constexpr (std::is_same_v<S, long double>) out = std::strtold(begin, &end);
  else {  // quad and other class types: their stream extraction is exact (Boost's float128
          // reads with strtoflt128), and may throw on a malformed token instead of failing
    std::istringstream in(token);
    try {
      in >> out;
    } catch (const std::exception&) {
      return false;
    }
    return !in.fail() && in.peek() == std::char_traits<char>::eof();
  }
  return end == begin + token.size();
}

inline bool parse_long(const std::string& token, long long& out) {
  if (token.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(token.c_str(), &end, 10);
  return errno == 0 && end == token.c_str() + token.size();
}

/// A token as error messages show it: at most 40 characters (then "..."), with control and
/// non-ASCII bytes written as \xNN, so that a message naming a value from a binary or garbage
/// file stays short and printable.
inline std::string shown(const std::string& token) {
  constexpr std::size_t max_shown = 40;
  std::string out;
  for (std::size_t i = 0; i < token.size() && i < max_shown; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (token.size() > max_shown) out += "...";
  return out;
}

/// Longest line a reader accepts. jampack's own lines are below 200 characters (an atom line of
/// 7 columns of 17 digits); extended XYZ comment lines of other programs may hold more keys. A
/// longer line is garbage (a binary file, a file without newlines) and is refused after this
/// many bytes instead of being read into memory whole.
inline constexpr std::size_t max_line_length = std::size_t(1) << 16;

/// Reads a text stream line by line, never holding more than max_line_length characters of a
/// line, counting lines (1-based, for messages) and, for seekable streams (files, strings), the
/// bytes still to come: what a count in a header is checked against before anything is
/// allocated for it. A trailing '\r' (a file written on Windows) is dropped.
class line_reader {
 public:
  line_reader(std::istream& in, std::string path) : m_in(in), m_path(std::move(path)) {
    // the size of a seekable stream; a pipe or an endless stream gives none
    const auto here = in.tellg();
    if (here != std::streampos(-1) && in.seekg(0, std::ios::end)) {
      const auto end = in.tellg();
      if (end != std::streampos(-1) && end >= here) m_remaining = static_cast<std::uint64_t>(end - here);
      in.seekg(here);
    }
    in.clear();
  }

  /// The next line without its newline; false at the end of the input.
  bool next(std::string& line) {
    line.clear();
    std::streambuf* buf = m_in.rdbuf();
    if (!buf) return false;
    bool any = false;
    for (;;) {
      const int c = buf->sbumpc();
      if (c == std::char_traits<char>::eof()) break;
      any = true;
      ++m_consumed;
      if (c == '\n') break;
      if (line.size() == max_line_length)
        throw_invalid(m_path, ":", m_line + 1, ": line is longer than ", max_line_length,
                      " characters (a binary file or no newlines?): ", shown(line));
      line += static_cast<char>(c);
    }
    if (!any) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    ++m_line;
    return true;
  }

  /// Number of the line last returned by next().
  long long line_number() const noexcept { return m_line; }
  /// Bytes after the line last returned, where the stream's size is known.
  std::optional<std::uint64_t> remaining() const noexcept {
    if (!m_remaining) return std::nullopt;
    return *m_remaining > m_consumed ? *m_remaining - m_consumed : 0;
  }
  const std::string& path() const noexcept { return m_path; }

 private:
  std::istream& m_in;
  std::string m_path;
  long long m_line = 0;
  std::uint64_t m_consumed = 0;
  std::optional<std::uint64_t> m_remaining;
};

/// Checks a count read from a header (line `line` of `path`) before anything is allocated for
/// it: it must fit jampack's index type, and the rest of `in`, where its size is known,
/// must have room for `count` records of at least `min_bytes` bytes each (the last one may lack
/// its newline). `what` names the records ("atom", "particle").
inline void check_count_fits(long long count, const char* what, std::uint64_t min_bytes, const line_reader& in,
                             long long line) {
  constexpr long long max_count = std::numeric_limits<std::int32_t>::max();
  if (count > max_count)
    throw_invalid(in.path(), ":", line, ": ", what, " count ", count, " is more than jampack's limit of ",
                  max_count, " particles");
  if (const auto rest = in.remaining()) {
    const std::uint64_t room = (*rest + 1) / min_bytes;
    if (static_cast<std::uint64_t>(count) > room)
      throw_invalid(in.path(), ":", line, ": ", what, " count ", count, " is more than the ", room, " ", what,
                    " lines of at least ", min_bytes - 1, " characters that the remaining ", *rest,
                    " bytes of the file can hold (a wrong count or a truncated file)");
  }
}

/// Whether a sizes label (the `sizes` metadata of jampack's files) is one word that both
/// formats write and read back unchanged: letters, digits, '_', '-' and '.'.
inline bool is_label(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

/// The whitespace-separated words of a line up to its first '#' (a comment). Whitespace is the
/// "C" locale's: what `std::istream >> std::string` skips, without a stream per line (the
/// readers' hot loop).
inline std::vector<std::string> split_words(const std::string& line) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r'; };
  const std::size_t end = std::min(line.find('#'), line.size());
  std::vector<std::string> w;
  for (std::size_t p = 0; p < end;) {
    while (p < end && space(line[p])) ++p;
    const std::size_t b = p;
    while (p < end && !space(line[p])) ++p;
    if (p > b) w.emplace_back(line, b, p - b);
  }
  return w;
}

template <class S>
S need_scalar(const std::string& tok, const std::string& what, const std::string& path, long long line) {
  S v{};
  if (!parse_scalar(tok, v)) throw_invalid(path, ":", line, ": ", what, " '", shown(tok), "' is not a number");
  using std::isfinite;
  if (!isfinite(v)) throw_invalid(path, ":", line, ": ", what, " is ", shown(tok), "; it must be finite");
  return v;
}

/// Writes `content` to `path` atomically: into a sibling temporary file, then rename.
inline void write_file_atomically(const std::string& path, const std::string& content) {
  atomic_file out(path);
  out.stream() << content;
  out.commit();
}

/// Opens `path` for reading as a seekable stream (so a line_reader knows its size). A directory
/// or a missing file is refused with a message that names it.
inline std::ifstream open_input(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw_invalid("input file '", path, "' is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_invalid("cannot open input file '", path, "'");
  return in;
}

}  // namespace jampack::detail
