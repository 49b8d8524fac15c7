#pragma once
/// \file
/// Output files that appear whole or not at all: written under a sibling temporary name
/// (`<name>.jampack-partial`) and moved into place by commit(). A run that fails or is killed
/// before commit() leaves no file under the final name, so a reader never sees half a table.

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <system_error>

#include "error.hpp"

namespace jampack {

class atomic_file {
 public:
  /// Opens the temporary file; throws invalid_input if it cannot be written.
  explicit atomic_file(const std::string& path)
      : m_target(path), m_tmp(m_target.parent_path() / (m_target.filename().string() + ".jampack-partial")),
        m_out(m_tmp, std::ios::binary | std::ios::trunc) {
    if (!m_out) detail::throw_invalid("cannot open '", m_tmp.string(), "' for writing");
    m_out.precision(std::numeric_limits<double>::max_digits10);
  }
  atomic_file(const atomic_file&) = delete;
  atomic_file& operator=(const atomic_file&) = delete;
  /// Without commit(), the temporary file is removed: nothing is left half-written.
  ~atomic_file() {
    if (m_open) {
      m_out.close();
      std::error_code ec;
      std::filesystem::remove(m_tmp, ec);
    }
  }

  std::ofstream& stream() noexcept { return m_out; }
  const std::string path() const { return m_target.string(); }

  /// Flushes, closes and renames onto the final path; throws invalid_input if any write failed.
  void commit() {
    m_out.flush();
    const bool good = static_cast<bool>(m_out);
    m_out.close();
    m_open = false;
    std::error_code ec;
    if (!good) {
      std::filesystem::remove(m_tmp, ec);
      detail::throw_invalid("writing '", m_target.string(), "' failed");
    }
    std::filesystem::rename(m_tmp, m_target, ec);
    if (ec) {
      std::filesystem::remove(m_tmp, ec);
      detail::throw_invalid("cannot move the finished file into place at '", m_target.string(), "'");
    }
  }

 private:
  std::filesystem::path m_target, m_tmp;
  std::ofstream m_out;
  bool m_open = true;
};

}  // namespace jampack
