#pragma once
/// \file
/// Configuration files by extension: `.xyz` is extended XYZ, anything else LAMMPS data.

#include <algorithm>
#include <fstream>
#include <string>

#include "../core/error.hpp"
#include "detail/text.hpp"
#include "extended_xyz.hpp"
#include "lammps_data.hpp"
#include "record.hpp"

namespace jampack {

namespace detail {
inline bool is_xyz_path(const std::string& path) {
  return path.size() >= 4 && path.compare(path.size() - 4, 4, ".xyz") == 0;
}
}  // namespace detail

template <class S>
[[nodiscard]] configuration_record<S> read_configuration(const std::string& path) {
  return detail::is_xyz_path(path) ? read_extended_xyz<S>(path) : read_lammps_data<S>(path);
}

template <class S>
void write_configuration(const std::string& path, const configuration_record<S>& r) {
  if (detail::is_xyz_path(path)) write_extended_xyz(path, r);
  else write_lammps_data(path, r);
}

/// The file of sample k of `samples`: `path` itself for one sample, else `_k` inserted before the
/// extension (`out.data` -> `out_3.data`), or appended where there is none.
[[nodiscard]] inline std::string sample_path(const std::string& path, int k, int samples) {
  if (samples == 1) return path;
  const auto dot = path.find_last_of('.'), slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + "_" + std::to_string(k);
  return path.substr(0, dot) + "_" + std::to_string(k) + path.substr(dot);
}

/// The dimension of a configuration file from its header alone (the readers' rule: jampack's
/// `dim 2` in the LAMMPS title line or `dim=2` in the extended XYZ comment line, else 3), so a
/// program can choose its compile-time dimension before reading the file in its scalar.
[[nodiscard]] inline int configuration_dimension(const std::string& path) {
  std::ifstream in(path);
  if (!in) detail::throw_invalid("cannot open input file '", path, "'");
  std::string line;
  if (detail::is_xyz_path(path)) {
    std::getline(in, line);
    std::getline(in, line);  // the comment line holds the key=value pairs (values may be quoted)
    for (const auto& [key, value] : detail::xyz_pairs(line, path))
      if (key == "dim") return value == "2" ? 2 : 3;
    return 3;
  }
  std::getline(in, line);  // the title: jampack's key/value pairs follow the word `jampack`
  const auto w = detail::split_words(line);
  const auto mark = std::find(w.begin(), w.end(), "jampack");
  for (auto k = static_cast<std::size_t>(mark - w.begin()) + 1; k + 1 < w.size(); k += 2)
    if (w[k] == "dim") return w[k + 1] == "2" ? 2 : 3;
  return 3;
}

}  // namespace jampack
