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
#include <cstdint>
#include <istream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "../observables/packing_fraction.hpp"
#include "detail/text.hpp"
#include "record.hpp"

namespace jampack {

/// The LAMMPS data text of a record.
template <class S>
std::string lammps_data_text(const configuration_record<S>& r) {
  using detail::format_scalar;
  check_record(r);
  const int nt = r.types.empty() ? 1 : *std::max_element(r.types.begin(), r.types.end());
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
    const S vol = r.dim == 3 ? sphere_volume<3>(d) : sphere_volume<2>(d);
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

/// Section keywords of LAMMPS data files (read_data). Atoms is read; any other section before
/// it is skipped line by line, and the first one after it ends the reading.
inline bool is_lammps_section(const std::vector<std::string>& w) {
  static const char* one_word[] = {"Atoms", "Velocities", "Masses", "Ellipsoids", "Lines", "Triangles", "Bodies",
                                   "Bonds", "Angles", "Dihedrals", "Impropers"};
  static const char* coeffs[] = {"Pair", "PairIJ", "Bond", "Angle", "Dihedral", "Improper", "BondBond",
                                 "BondAngle", "MiddleBondTorsion", "EndBondTorsion", "AngleTorsion",
                                 "AngleAngleTorsion", "BondBond13", "AngleAngle"};
  if (w.size() == 1)
    return std::any_of(std::begin(one_word), std::end(one_word), [&](const char* k) { return w[0] == k; });
  if (w.size() == 2 && w[1] == "Coeffs")
    return std::any_of(std::begin(coeffs), std::end(coeffs), [&](const char* k) { return w[0] == k; });
  return false;
}

/// Header lines of LAMMPS data files that jampack accepts and does not need: counts of bonds,
/// angles, ..., of their types, and the `extra ... per atom` lines. LAMMPS refuses any other
/// header line ("Unknown identifier in data file"), and so does jampack: a file of garbage is
/// refused at its first garbage line, not read to its end.
inline bool is_ignored_lammps_header(const std::vector<std::string>& w) {
  static const char* counts[] = {"bonds", "angles", "dihedrals", "impropers", "ellipsoids", "lines", "triangles", "bodies"};
  static const char* kinds[] = {"bond", "angle", "dihedral", "improper"};
  const auto in = [](const auto& list, const std::string& x) {
    return std::any_of(std::begin(list), std::end(list), [&](const char* k) { return x == k; });
  };
  long long c = 0;
  if (w.empty() || !parse_long(w[0], c)) return false;
  if (w.size() == 2) return in(counts, w[1]);
  if (w.size() == 3) return w[2] == "types" && in(kinds, w[1]);
  if (w.size() == 5) return w[1] == "extra" && w[3] == "per" && w[4] == "atom" && (in(kinds, w[2]) || w[2] == "special");
  return false;
}

}  // namespace detail

/// Parses LAMMPS data (`atom_style sphere`) from a stream. `path` only labels the error
/// messages. Bounded whatever the input: a line longer than detail::max_line_length, a header
/// line LAMMPS would not accept, or an atom count larger than the rest of a seekable stream can
/// hold (at least 14 bytes an atom line) is refused before anything is allocated for it, and the
/// reading stops after the Atoms section. Throws invalid_input naming the value and its line.
template <class S>
configuration_record<S> parse_lammps_data(std::istream& stream, const std::string& path = "<stream>") {
  using detail::need_scalar;
  using detail::shown;
  using detail::throw_invalid;
  using std::isfinite;
  detail::line_reader in(stream, path);
  configuration_record<S> r;
  std::string line;
  long long natoms = -1, ntypes = -1;
  S lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  bool have[3] = {false, false, false};
  bool have_tilt = false;
  S xy = 0, xz = 0;
  bool have_strain = false;
  if (in.next(line)) {  // the title line: free text; jampack's metadata follow the word `jampack`
    std::istringstream h(line);
    std::vector<std::string> w;
    for (std::string t; h >> t;) w.push_back(t);
    const auto mark = std::find(w.begin(), w.end(), "jampack");
    for (auto k = static_cast<std::size_t>(mark - w.begin()) + 1; k + 1 < w.size(); k += 2) {
      if (w[k] == "dim") {
        if (w[k + 1] != "2" && w[k + 1] != "3") throw_invalid(path, ":1: dim is '", shown(w[k + 1]), "'; it must be 2 or 3");
        r.dim = w[k + 1] == "2" ? 2 : 3;
      } else if (w[k] == "sizes") {
        if (!detail::is_label(w[k + 1]))
          throw_invalid(path, ":1: sizes label '", shown(w[k + 1]), "' is not a word of letters, digits, '_', '-' and '.'");
        r.sizes_label = w[k + 1];
      } else if (w[k] == "strain") {
        r.strain = need_scalar<S>(w[k + 1], "strain", path, 1);
        have_strain = true;
      }
    }
  }
  // header lines up to the first section keyword, then sections; Atoms is read, others skipped
  bool atoms_done = false;
  std::string skipping;  // the section being skipped, if any
  while (in.next(line)) {
    const long long ln = in.line_number();
    const auto w = detail::split_words(line);
    if (w.empty()) continue;
    const bool section = detail::is_lammps_section(w);
    if (atoms_done) {
      // the next section (Velocities, Bonds, ...) is not needed; anything else is a surplus atom
      if (!section) throw_invalid(path, ":", ln, ": Atoms section holds more than the ", natoms, " atoms the header declares");
      if (w[0] == "Atoms") throw_invalid(path, ":", ln, ": a second Atoms section");
      break;
    }
    if (!skipping.empty() && !section) {
      long long first = 0;
      if (!detail::parse_long(w[0], first))
        throw_invalid(path, ":", ln, ": '", shown(line), "' is neither a line of the ", skipping, " section nor a section keyword");
      continue;
    }
    if (section && w[0] != "Atoms") {
      skipping = w[0];
      continue;
    }
    if (!section) {  // a header line
      if (w.size() == 2 && w[1] == "atoms") {
        if (natoms >= 0) throw_invalid(path, ":", ln, ": a second 'atoms' count line");
        if (!detail::parse_long(w[0], natoms) || natoms < 0) throw_invalid(path, ":", ln, ": atom count '", shown(w[0]), "' is not a count");
        detail::check_count_fits(natoms, "atom", 14, in, ln);  // "1 1 1 1 0 0 0\n"
      } else if (w.size() == 3 && w[1] == "atom" && w[2] == "types") {
        if (!detail::parse_long(w[0], ntypes) || ntypes < 1 || ntypes > std::numeric_limits<int>::max())
          throw_invalid(path, ":", ln, ": atom type count '", shown(w[0]), "' is not a positive count");
      } else if (w.size() == 4 && (w[2] == "xlo" || w[2] == "ylo" || w[2] == "zlo") && w[3].size() == 3 &&
                 w[3][0] == w[2][0] && w[3].substr(1) == "hi") {
        const int k = w[2][0] - 'x';
        if (have[k]) throw_invalid(path, ":", ln, ": a second ", w[2], " ", w[3], " line");
        lo[k] = need_scalar<S>(w[0], w[2], path, ln);
        hi[k] = need_scalar<S>(w[1], w[3], path, ln);
        if (!(hi[k] > lo[k])) throw_invalid(path, ":", ln, ": box extent ", w[2], " ", w[0], " ", w[3], " ", w[1], " is empty");
        if (!isfinite(hi[k] - lo[k]))
          throw_invalid(path, ":", ln, ": box extent ", w[2], " ", w[0], " ", w[3], " ", w[1], " has no finite length");
        have[k] = true;
      } else if (w.size() == 6 && w[3] == "xy" && w[4] == "xz" && w[5] == "yz") {
        if (have_tilt) throw_invalid(path, ":", ln, ": a second xy xz yz line");
        xy = need_scalar<S>(w[0], "xy", path, ln);
        xz = need_scalar<S>(w[1], "xz", path, ln);
        const S yz = need_scalar<S>(w[2], "yz", path, ln);
        if (yz != S(0)) throw_invalid(path, ":", ln, ": tilt yz is ", w[2], "; jampack boxes shear x only (yz must be 0)");
        have_tilt = true;
      } else if (!detail::is_ignored_lammps_header(w)) {
        if (natoms < 0)
          throw_invalid(path, ":", ln, ": '", shown(line), "' is not a LAMMPS data header line (no 'atoms' count before it: not a LAMMPS data file?)");
        throw_invalid(path, ":", ln, ": '", shown(line), "' is not a LAMMPS data header line or section keyword");
      }
      continue;
    }
    // the Atoms section
    const auto hash = line.find('#');
    if (hash != std::string::npos) {
      std::istringstream c(line.substr(hash + 1));
      std::string style;
      if (c >> style && style != "sphere")
        throw_invalid(path, ":", ln, ": Atoms section style '", shown(style), "' is not sphere");
    }
    if (natoms < 0) throw_invalid(path, ":", ln, ": Atoms section before the 'atoms' count");
    for (int k = 0; k < 3; ++k)
      if (!have[k]) throw_invalid(path, ": box extent along axis ", k, " is missing before the Atoms section");
    // atoms in file order (memory grows with the lines actually read), placed by id at the end
    const auto n = static_cast<std::size_t>(natoms);
    std::vector<std::int32_t> ids;
    std::vector<long long> lines;
    std::vector<S> coords, diameters;
    std::vector<int> types;
    while (ids.size() < n && in.next(line)) {
      const long long al = in.line_number();
      const auto a = detail::split_words(line);
      if (a.empty()) continue;
      if (a.size() != 7 && a.size() != 10)
        throw_invalid(path, ":", al, ": atom line has ", a.size(), " columns; sphere style needs id type diameter density x y z [ix iy iz]");
      long long id = 0, type = 0;
      if (!detail::parse_long(a[0], id) || id < 1 || id > natoms) throw_invalid(path, ":", al, ": atom id '", shown(a[0]), "' is not in 1..", natoms);
      if (!detail::parse_long(a[1], type) || type < 1) throw_invalid(path, ":", al, ": atom type '", shown(a[1]), "' is not a positive integer");
      if (ntypes > 0 ? type > ntypes : type > std::numeric_limits<int>::max())
        throw_invalid(path, ":", al, ": atom type ", type, " is not in 1..", ntypes > 0 ? ntypes : std::numeric_limits<int>::max(),
                      ntypes > 0 ? " (the header's atom types)" : "");
      const S d = need_scalar<S>(a[2], "diameter", path, al);
      if (!(d > 0)) throw_invalid(path, ":", al, ": diameter of atom ", id, " is ", a[2], "; diameters must be > 0");
      // the density only has to be a number: jampack gives every particle mass 1
      if (S rho{}; !detail::parse_scalar(a[3], rho)) throw_invalid(path, ":", al, ": density '", shown(a[3]), "' is not a number");
      long long image[3] = {0, 0, 0};
      if (a.size() == 10)
        for (int k = 0; k < 3; ++k)
          if (!detail::parse_long(a[static_cast<std::size_t>(7 + k)], image[k]))
            throw_invalid(path, ":", al, ": image flag '", shown(a[static_cast<std::size_t>(7 + k)]), "' is not an integer");
      S c[3];
      for (int k = 0; k < 3; ++k) c[k] = need_scalar<S>(a[static_cast<std::size_t>(4 + k)], "coordinate", path, al) - lo[k];
      // unwrap image flags through the triclinic cell vectors a=(Lx,0,0) b=(xy,Ly,0) c=(xz,yz,Lz)
      if (image[0] || image[1] || image[2]) {
        c[0] += S(image[0]) * (hi[0] - lo[0]) + S(image[1]) * xy + S(image[2]) * xz;
        c[1] += S(image[1]) * (hi[1] - lo[1]);
        c[2] += S(image[2]) * (hi[2] - lo[2]);
      }
      for (int k = 0; k < 3; ++k)
        if (!isfinite(c[k]))
          throw_invalid(path, ":", al, ": coordinate ", k, " of atom ", id, " is ", c[k],
                        " relative to the box origin (with its image flags); it must be finite");
      ids.push_back(static_cast<std::int32_t>(id));
      lines.push_back(al);
      for (int k = 0; k < r.dim; ++k) coords.push_back(c[k]);
      diameters.push_back(d);
      types.push_back(static_cast<int>(type));
    }
    if (ids.size() < n) throw_invalid(path, ": file ends after ", ids.size(), " of ", natoms, " atoms (truncated?)");
    // every id 1..N once: N ids in 1..N without a repeat
    std::vector<std::int32_t> where(n, -1);
    for (std::size_t k = 0; k < n; ++k) {
      auto& slot = where[static_cast<std::size_t>(ids[k] - 1)];
      if (slot >= 0)
        throw_invalid(path, ":", lines[k], ": atom id ", ids[k], " appears twice (first on line ", lines[static_cast<std::size_t>(slot)], ")");
      slot = static_cast<std::int32_t>(k);
    }
    const auto dim = static_cast<std::size_t>(r.dim);
    r.coords.resize(dim * n);
    r.diameters.resize(n);
    r.types.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(where[i]);
      for (std::size_t j = 0; j < dim; ++j) r.coords[dim * i + j] = coords[dim * k + j];
      r.diameters[i] = diameters[k];
      r.types[i] = types[k];
    }
    atoms_done = true;
  }
  if (stream.bad()) throw_invalid("reading '", path, "' failed");
  if (natoms < 0) throw_invalid(path, ": no 'atoms' count line: not a LAMMPS data file");
  if (!atoms_done) throw_invalid(path, ": no Atoms section (truncated?)");
  if (r.dim == 2 && xz != S(0)) throw_invalid(path, ": 2D file with tilt xz = ", xz, "; 2D boxes shear x by y (xy)");
  if (r.dim == 3 && xy != S(0)) throw_invalid(path, ": 3D file with tilt xy = ", xy, "; 3D boxes shear x by z (xz)");
  for (int k = 0; k < 3; ++k) r.lengths[static_cast<std::size_t>(k)] = hi[k] - lo[k];
  if (r.dim == 2) r.lengths[2] = S(1);
  r.tilt = r.dim == 2 ? xy : xz;
  if (!have_strain) r.strain = r.tilt / r.lengths[static_cast<std::size_t>(r.dim - 1)];
  try {
    check_record(r);
  } catch (const invalid_input& e) {
    throw_invalid(path, ": ", e.what());
  }
  return r;
}

/// Parses LAMMPS data text; see the stream overload.
template <class S>
configuration_record<S> parse_lammps_data(const std::string& text, const std::string& path = "<text>") {
  std::istringstream in(text);
  return parse_lammps_data<S>(in, path);
}

/// Reads a LAMMPS data file, line by line (never the whole file at once).
template <class S>
configuration_record<S> read_lammps_data(const std::string& path) {
  auto in = detail::open_input(path);
  return parse_lammps_data<S>(in, path);
}

}  // namespace jampack
