#pragma once
/// \file
/// Extended XYZ (the ASE/OVITO convention): line 1 the particle count, line 2 key=value pairs
/// with `Lattice="a b c"` (cell vectors a = (L_x,0,0), b, c; the tilt sits in the gradient
/// vector), `Properties=species:S:1:pos:R:3:radius:R:1`, `pbc`, and jampack's `dim` and
/// `strain`; then one line a particle. Scalars use max_digits10 digits, so files read back bit
/// for bit. 2D configurations are written with z = 0, c = (0,0,1) and pbc="T T F".

#include <sstream>
#include <string>

#include "detail/text.hpp"
#include "lammps_data.hpp"
#include "record.hpp"

namespace jampack {

template <class S>
std::string extended_xyz_text(const configuration_record<S>& r) {
  using detail::format_scalar;
  const auto f = [](S v) { return format_scalar(v); };
  std::ostringstream o;
  o << r.size() << "\n";
  const std::string z = "0";
  o << "Lattice=\"" << f(r.lengths[0]) << " 0 0 ";
  if (r.dim == 3) o << "0 " << f(r.lengths[1]) << " 0 " << f(r.tilt) << " 0 " << f(r.lengths[2]);
  else o << f(r.tilt) << " " << f(r.lengths[1]) << " 0 0 0 1";
  o << "\" Properties=species:S:1:pos:R:3:radius:R:1 pbc=\"" << (r.dim == 3 ? "T T T" : "T T F")
    << "\" dim=" << r.dim << " sizes=" << r.sizes_label << " strain=" << f(r.strain) << "\n";
  for (index_type i = 0; i < r.size(); ++i) {
    o << r.types[static_cast<std::size_t>(i)];
    for (int k = 0; k < 3; ++k)
      o << " " << (k < r.dim ? f(r.coords[static_cast<std::size_t>(r.dim * i + k)]) : z);
    o << " " << f(r.diameters[static_cast<std::size_t>(i)] / S(2)) << "\n";
  }
  return o.str();
}

template <class S>
void write_extended_xyz(const std::string& path, const configuration_record<S>& r) {
  detail::write_file_atomically(path, extended_xyz_text(r));
}

template <class S>
configuration_record<S> parse_extended_xyz(const std::string& text, const std::string& path = "<text>") {
  using detail::need_scalar;
  using detail::throw_invalid;
  std::istringstream in(text);
  std::string line;
  long long n = -1;
  if (!std::getline(in, line) || !detail::parse_long(detail::split_words(line).empty() ? "" : detail::split_words(line)[0], n) || n < 0)
    throw_invalid(path, ":1: first line '", line, "' is not a particle count");
  if (!std::getline(in, line)) throw_invalid(path, ": no comment line (truncated?)");
  configuration_record<S> r;
  const auto value_of = [&](const std::string& key) -> std::string {
    const auto p = line.find(key + "=");
    if (p == std::string::npos) return {};
    auto b = p + key.size() + 1;
    if (b < line.size() && line[b] == '"') {
      const auto e = line.find('"', b + 1);
      if (e == std::string::npos) throw_invalid(path, ":2: unterminated quote after ", key);
      return line.substr(b + 1, e - b - 1);
    }
    const auto e = line.find(' ', b);
    return line.substr(b, e == std::string::npos ? std::string::npos : e - b);
  };
  const std::string lattice = value_of("Lattice");
  if (lattice.empty()) throw_invalid(path, ":2: no Lattice=\"...\" on the comment line");
  const std::string dim = value_of("dim");
  r.dim = dim == "2" ? 2 : 3;
  if (auto s = value_of("sizes"); !s.empty()) r.sizes_label = s;
  std::istringstream lat(lattice);
  S h[9];
  for (int k = 0; k < 9; ++k) {
    std::string t;
    if (!(lat >> t)) throw_invalid(path, ":2: Lattice has fewer than 9 numbers");
    h[k] = need_scalar<S>(t, "lattice entry", path, 2);
  }
  // a = h[0..2], b = h[3..5], c = h[6..8]; jampack cells are diag(L) plus the shear tilt
  r.lengths = {h[0], h[4], r.dim == 3 ? h[8] : S(1)};
  r.tilt = r.dim == 3 ? h[6] : h[3];
  const bool other = r.dim == 3 ? (h[1] != 0 || h[2] != 0 || h[3] != 0 || h[5] != 0 || h[7] != 0)
                                : (h[1] != 0 || h[2] != 0 || h[5] != 0);
  if (other) throw_invalid(path, ":2: Lattice \"", lattice, "\" is not a box sheared along x only");
  for (int k = 0; k < r.dim; ++k)
    if (!(r.lengths[static_cast<std::size_t>(k)] > 0))
      throw_invalid(path, ":2: box length along axis ", k, " is ", r.lengths[static_cast<std::size_t>(k)], " in Lattice \"", lattice, "\"; it must be > 0");
  if (auto s = value_of("strain"); !s.empty()) r.strain = need_scalar<S>(s, "strain", path, 2);
  else r.strain = r.tilt / r.lengths[static_cast<std::size_t>(r.dim - 1)];
  const auto count = static_cast<std::size_t>(n);
  r.coords.assign(count * static_cast<std::size_t>(r.dim), S(0));
  r.diameters.assign(count, S(0));
  r.types.assign(count, 1);
  for (std::size_t i = 0; i < count; ++i) {
    if (!std::getline(in, line)) throw_invalid(path, ": file ends after ", i, " of ", n, " particles (truncated?)");
    const auto w = detail::split_words(line);
    const int ln = static_cast<int>(i) + 3;
    if (w.size() != 5) throw_invalid(path, ":", ln, ": particle line has ", w.size(), " columns; expected species x y z radius");
    long long t = 1;
    r.types[i] = detail::parse_long(w[0], t) && t > 0 ? static_cast<int>(t) : 1;
    for (int k = 0; k < r.dim; ++k)
      r.coords[i * static_cast<std::size_t>(r.dim) + static_cast<std::size_t>(k)] = need_scalar<S>(w[static_cast<std::size_t>(1 + k)], "coordinate", path, ln);
    const S radius = need_scalar<S>(w[4], "radius", path, ln);
    if (!(radius > 0)) throw_invalid(path, ":", ln, ": radius is ", w[4], "; it must be > 0");
    r.diameters[i] = S(2) * radius;
  }
  return r;
}

template <class S>
configuration_record<S> read_extended_xyz(const std::string& path) {
  return parse_extended_xyz<S>(detail::read_file(path), path);
}

}  // namespace jampack
