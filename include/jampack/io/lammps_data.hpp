#pragma once
/// \file
/// LAMMPS data files, `atom_style sphere` (columns: id type diameter density x y z), with a
/// triclinic box (xy xz yz). They open in LAMMPS (read_data) and OVITO, and jampack reads its own
/// files back bit for bit: every scalar is printed with max_digits10 significant digits (17 for
/// double) and parsed exactly. The first line, a free comment in LAMMPS, carries jampack's
/// metadata: `jampack dim 3 sizes bd strain <gamma>`, which keeps the accumulated strain (the
/// tilt alone only knows it modulo L_x / L_g). 2D files have zlo zhi = -0.5 0.5 and z = 0; the
/// shear tilt is xy in 2D and xz in 3D. Density is chosen so that every particle has mass 1.

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "detail/text.hpp"
#include "record.hpp"

namespace jampack {

/// The LAMMPS data text of a record.
template <class S>
std::string lammps_data_text(const configuration_record<S>& r) {
  using detail::format_scalar;
  const int nt = *std::max_element(r.types.begin(), r.types.end());
  std::ostringstream o;
  o << "LAMMPS data file: jampack dim " << r.dim << " sizes " << r.sizes_label << " strain "
    << format_scalar(r.strain) << "\n\n";
  o << r.size() << " atoms\n" << nt << " atom types\n\n";
  o << "0 " << format_scalar(r.lengths[0]) << " xlo xhi\n";
  o << "0 " << format_scalar(r.lengths[1]) << " ylo yhi\n";
  if (r.dim == 3) o << "0 " << format_scalar(r.lengths[2]) << " zlo zhi\n";
  else o << "-0.5 0.5 zlo zhi\n";
  const S zero(0);
  o << format_scalar(r.dim == 2 ? r.tilt : zero) << " " << format_scalar(r.dim == 3 ? r.tilt : zero)
    << " 0 xy xz yz\n\n";
  o << "Atoms # sphere\n\n";
  for (index_type i = 0; i < r.size(); ++i) {
    const S d = r.diameters[static_cast<std::size_t>(i)];
    const S pi = std::numbers::pi_v<S>;
    const S vol = r.dim == 3 ? pi / S(6) * d * d * d : pi / S(4) * d * d;
    o << (i + 1) << " " << r.types[static_cast<std::size_t>(i)] << " " << format_scalar(d) << " "
      << format_scalar(S(1) / vol);
    for (int k = 0; k < 3; ++k)
      o << " " << (k < r.dim ? format_scalar(r.coords[static_cast<std::size_t>(r.dim * i + k)]) : std::string("0"));
    o << "\n";
  }
  return o.str();
}

/// Writes a LAMMPS data file; all or nothing (see detail::write_file_atomically).
template <class S>
void write_lammps_data(const std::string& path, const configuration_record<S>& r) {
  detail::write_file_atomically(path, lammps_data_text(r));
}

namespace detail {

inline std::vector<std::string> split_words(const std::string& line) {
  std::istringstream in(line.substr(0, line.find('#')));
  std::vector<std::string> w;
  for (std::string t; in >> t;) w.push_back(t);
  return w;
}

template <class S>
S need_scalar(const std::string& tok, const std::string& what, const std::string& path, int line) {
  S v{};
  if (!parse_scalar(tok, v)) throw_invalid(path, ":", line, ": ", what, " '", tok, "' is not a number");
  using std::isfinite;
  if (!isfinite(v)) throw_invalid(path, ":", line, ": ", what, " is ", tok, "; it must be finite");
  return v;
}

}  // namespace detail

/// Parses LAMMPS data text (`atom_style sphere`). `path` only labels the error messages.
template <class S>
configuration_record<S> parse_lammps_data(const std::string& text, const std::string& path = "<text>") {
  using detail::need_scalar;
  using detail::throw_invalid;
  configuration_record<S> r;
  std::istringstream in(text);
  std::string line;
  int ln = 0;
  long long natoms = -1;
  S lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  bool have[3] = {false, false, false};
  S xy = 0, xz = 0;
  bool have_strain = false;
  if (std::getline(in, line)) {  // header comment: jampack metadata, if any
    ++ln;
    std::istringstream h(line);
    std::vector<std::string> w;
    for (std::string t; h >> t;) w.push_back(t);
    for (std::size_t k = 0; k + 1 < w.size(); ++k) {
      if (w[k] == "dim") r.dim = w[k + 1] == "2" ? 2 : 3;
      if (w[k] == "sizes") r.sizes_label = w[k + 1];
      if (w[k] == "strain") {
        r.strain = need_scalar<S>(w[k + 1], "strain", path, ln);
        have_strain = true;
      }
    }
  }
  bool atoms_done = false;
  while (std::getline(in, line)) {
    ++ln;
    const auto w = detail::split_words(line);
    if (w.empty()) continue;
    if (w.size() == 2 && w[1] == "atoms") {
      if (!detail::parse_long(w[0], natoms) || natoms < 0) throw_invalid(path, ":", ln, ": atom count '", w[0], "' is not a count");
    } else if (w.size() == 4 && w[3].size() == 2 * 1 + 1 && w[3][1] == 'h' && w[2].size() == 3 && w[2][1] == 'l') {
      const int k = w[2][0] == 'x' ? 0 : w[2][0] == 'y' ? 1 : w[2][0] == 'z' ? 2 : -1;
      if (k < 0) throw_invalid(path, ":", ln, ": unknown box line '", line, "'");
      lo[k] = need_scalar<S>(w[0], w[2], path, ln);
      hi[k] = need_scalar<S>(w[1], w[3], path, ln);
      if (!(hi[k] > lo[k])) throw_invalid(path, ":", ln, ": box extent ", w[2], " ", w[0], " ", w[3], " ", w[1], " is empty");
      have[k] = true;
    } else if (w.size() == 6 && w[3] == "xy") {
      xy = need_scalar<S>(w[0], "xy", path, ln);
      xz = need_scalar<S>(w[1], "xz", path, ln);
      const S yz = need_scalar<S>(w[2], "yz", path, ln);
      if (yz != S(0)) throw_invalid(path, ":", ln, ": tilt yz is ", w[2], "; jampack boxes shear x only (yz must be 0)");
    } else if (w[0] == "Atoms") {
      if (line.find('#') != std::string::npos && line.find("sphere") == std::string::npos)
        throw_invalid(path, ":", ln, ": Atoms section style '", line.substr(line.find('#') + 1), "' is not sphere");
      if (natoms < 0) throw_invalid(path, ":", ln, ": Atoms section before the 'atoms' count");
      for (int k = 0; k < 3; ++k)
        if (!have[k]) throw_invalid(path, ": box extent along axis ", k, " is missing before the Atoms section");
      const auto n = static_cast<std::size_t>(natoms);
      r.coords.assign(static_cast<std::size_t>(r.dim) * n, S(0));
      r.diameters.assign(n, S(0));
      r.types.assign(n, 0);
      std::vector<bool> seen(n, false);
      std::size_t got = 0;
      while (got < n && std::getline(in, line)) {
        ++ln;
        const auto a = detail::split_words(line);
        if (a.empty()) continue;
        if (a.size() != 7 && a.size() != 10)
          throw_invalid(path, ":", ln, ": atom line has ", a.size(), " columns; sphere style needs id type diameter density x y z [ix iy iz]");
        long long id = 0, type = 0;
        if (!detail::parse_long(a[0], id) || id < 1 || id > natoms) throw_invalid(path, ":", ln, ": atom id '", a[0], "' is not in 1..", natoms);
        if (seen[static_cast<std::size_t>(id - 1)]) throw_invalid(path, ":", ln, ": atom id ", id, " appears twice");
        if (!detail::parse_long(a[1], type) || type < 1) throw_invalid(path, ":", ln, ": atom type '", a[1], "' is not a positive integer");
        const auto i = static_cast<std::size_t>(id - 1);
        seen[i] = true;
        const S d = need_scalar<S>(a[2], "diameter", path, ln);
        if (!(d > 0)) throw_invalid(path, ":", ln, ": diameter of atom ", id, " is ", a[2], "; diameters must be > 0");
        r.diameters[i] = d;
        r.types[i] = static_cast<int>(type);
        long long image[3] = {0, 0, 0};
        if (a.size() == 10)
          for (int k = 0; k < 3; ++k)
            if (!detail::parse_long(a[static_cast<std::size_t>(7 + k)], image[k])) throw_invalid(path, ":", ln, ": image flag '", a[static_cast<std::size_t>(7 + k)], "' is not an integer");
        S c[3];
        for (int k = 0; k < 3; ++k) c[k] = need_scalar<S>(a[static_cast<std::size_t>(4 + k)], "coordinate", path, ln) - lo[k];
        // unwrap image flags through the triclinic cell vectors a=(Lx,0,0) b=(xy,Ly,0) c=(xz,yz,Lz)
        if (image[0] || image[1] || image[2]) {
          c[0] += S(image[0]) * (hi[0] - lo[0]) + S(image[1]) * xy + S(image[2]) * xz;
          c[1] += S(image[1]) * (hi[1] - lo[1]);
          c[2] += S(image[2]) * (hi[2] - lo[2]);
        }
        for (int k = 0; k < r.dim; ++k) r.coords[i * static_cast<std::size_t>(r.dim) + static_cast<std::size_t>(k)] = c[k];
        ++got;
      }
      if (got < n) throw_invalid(path, ": file ends after ", got, " of ", natoms, " atoms (truncated?)");
      atoms_done = true;
    } else if (atoms_done) {
      // the next section (Velocities, Bonds, ...) is not needed; anything else is a surplus atom
      static const char* sections[] = {"Velocities", "Masses", "Bonds", "Angles", "Dihedrals", "Impropers",
                                       "Ellipsoids", "Lines", "Triangles", "Bodies", "Pair", "PairIJ"};
      const bool section = std::any_of(std::begin(sections), std::end(sections), [&](const char* k) { return w[0] == k; });
      if (!section) throw_invalid(path, ":", ln, ": Atoms section holds more than the ", natoms, " atoms the header declares");
      break;
    }
  }
  if (natoms < 0) throw_invalid(path, ": no 'atoms' count line: not a LAMMPS data file");
  if (!atoms_done) throw_invalid(path, ": no Atoms section (truncated?)");
  if (r.dim == 2 && xz != S(0)) throw_invalid(path, ": 2D file with tilt xz = ", xz, "; 2D boxes shear x by y (xy)");
  if (r.dim == 3 && xy != S(0)) throw_invalid(path, ": 3D file with tilt xy = ", xy, "; 3D boxes shear x by z (xz)");
  for (int k = 0; k < 3; ++k) r.lengths[static_cast<std::size_t>(k)] = hi[k] - lo[k];
  if (r.dim == 2) r.lengths[2] = S(1);
  r.tilt = r.dim == 2 ? xy : xz;
  if (!have_strain) r.strain = r.tilt / r.lengths[static_cast<std::size_t>(r.dim - 1)];
  return r;
}

template <class S>
configuration_record<S> read_lammps_data(const std::string& path) {
  return parse_lammps_data<S>(detail::read_file(path), path);
}

}  // namespace jampack
