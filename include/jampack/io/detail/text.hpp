#pragma once
/// \file
/// Text helpers for the file formats: exact scalar printing and parsing, and all-or-nothing
/// file output (a temporary file renamed into place, so a failed write leaves nothing behind).

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>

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
  else {  // quad and other class types: their stream extraction is exact
    std::istringstream in(token);
    in >> out;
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

/// Writes `content` to `path` atomically: into a sibling temporary file, then rename.
inline void write_file_atomically(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path tmp = target.parent_path() / (target.filename().string() + ".jampack-partial");
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw_invalid("cannot open '", tmp.string(), "' for writing");
    out << content;
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw_invalid("writing '", path, "' failed");
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw_invalid("cannot move the finished file into place at '", path, "'");
  }
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_invalid("cannot open input file '", path, "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace jampack::detail
