#pragma once
/// \file
/// Extended XYZ (the ASE/OVITO convention): line 1 the particle count, line 2 key=value pairs
/// with `Lattice="a b c"` (cell vectors a = (L_x,0,0), b, c; the tilt sits in the gradient
/// vector), `Properties=species:S:1:pos:R:3:radius:R:1`, `pbc`, and jampack's `dim` and
/// `strain`; then one line a particle. Scalars use max_digits10 digits, so files read back bit
/// for bit. 2D configurations are written with z = 0, c = (0,0,1) and pbc="T T F".

#include <cmath>
#include <istream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "detail/text.hpp"
#include "record.hpp"

namespace jampack {

namespace detail {
/// `Lattice="a b c"` of a record: a = (L_x,0,0); the tilt in the gradient vector; 2D c = (0,0,1).
template <class S>
std::string xyz_lattice(const configuration_record<S>& r) {
  const auto f = [](S v) { return format_scalar(v); };
  std::string s = "Lattice=\"" + f(r.lengths[0]) + " 0 0 ";
  if (r.dim == 3) s += "0 " + f(r.lengths[1]) + " 0 " + f(r.tilt) + " 0 " + f(r.lengths[2]);
  else s += f(r.tilt) + " " + f(r.lengths[1]) + " 0 0 0 1";
  return s + "\"";
}
}  // namespace detail

template <class S>
std::string extended_xyz_text(const configuration_record<S>& r) {
  using detail::format_scalar;
  check_record(r);
  const auto f = [](S v) { return format_scalar(v); };
  std::ostringstream o;
  o << r.size() << "\n";
  const std::string z = "0";
  o << detail::xyz_lattice(r);
  o << " Properties=species:S:1:pos:R:3:radius:R:1 pbc=\"" << (r.dim == 3 ? "T T T" : "T T F")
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

namespace detail {

/// The key=value pairs of an extended XYZ comment line, in order: a value is "quoted" (it may
/// hold spaces) or runs to the next whitespace; a bare key (a flag, or free text) has an empty
/// value.
inline std::vector<std::pair<std::string, std::string>> xyz_pairs(const std::string& line, const std::string& path) {
  std::vector<std::pair<std::string, std::string>> out;
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; };
  std::size_t p = 0;
  while (p < line.size()) {
    while (p < line.size() && space(line[p])) ++p;
    if (p == line.size()) break;
    const std::size_t kb = p;
    while (p < line.size() && !space(line[p]) && line[p] != '=') ++p;
    std::string key = line.substr(kb, p - kb), value;
    if (p < line.size() && line[p] == '=') {
      ++p;
      if (p < line.size() && line[p] == '"') {
        const auto e = line.find('"', p + 1);
        if (e == std::string::npos) throw_invalid(path, ":2: unterminated quote after ", shown(key));
        value = line.substr(p + 1, e - p - 1);
        p = e + 1;
      } else {
        const std::size_t vb = p;
        while (p < line.size() && !space(line[p])) ++p;
        value = line.substr(vb, p - vb);
      }
    }
    out.emplace_back(std::move(key), std::move(value));
  }
  return out;
}

/// Where the columns jampack reads sit in a particle line, from `Properties=name:type:count:...`
/// (type S string, R real, I integer, L logical): pos:R:3 and radius:R:1 are needed, species
/// (S or I, one column) is optional; other properties are skipped.
struct xyz_columns {
  static constexpr std::size_t none = static_cast<std::size_t>(-1);
  std::size_t count = 5;
  std::size_t species = 0;
  std::size_t pos = 1;
  std::size_t radius = 4;
};

inline xyz_columns xyz_columns_of(const std::string& properties, const std::string& path) {
  xyz_columns c;
  c.species = c.pos = c.radius = xyz_columns::none;
  std::vector<std::string> f;
  for (std::size_t b = 0;;) {
    const auto e = properties.find(':', b);
    f.push_back(properties.substr(b, e == std::string::npos ? std::string::npos : e - b));
    if (e == std::string::npos) break;
    b = e + 1;
  }
  if (f.size() % 3 != 0) throw_invalid(path, ":2: Properties \"", shown(properties), "\" is not a list of name:type:count");
  std::size_t column = 0;
  for (std::size_t k = 0; k < f.size(); k += 3) {
    const std::string& name = f[k];
    const std::string& type = f[k + 1];
    long long n = 0;
    if (!(type == "S" || type == "R" || type == "I" || type == "L") || !parse_long(f[k + 2], n) || n < 1 || n > 1000)
      throw_invalid(path, ":2: Properties entry '", shown(name + ":" + type + ":" + f[k + 2]), "' is not name:S|R|I|L:count");
    if (name == "pos" && type == "R" && n == 3) c.pos = column;
    if (name == "radius" && type == "R" && n == 1) c.radius = column;
    if (name == "species" && (type == "S" || type == "I") && n == 1) c.species = column;
    column += static_cast<std::size_t>(n);
  }
  if (c.pos == xyz_columns::none) throw_invalid(path, ":2: Properties \"", shown(properties), "\" has no pos:R:3");
  if (c.radius == xyz_columns::none)
    throw_invalid(path, ":2: Properties \"", shown(properties), "\" has no radius:R:1 (jampack needs every particle's size)");
  c.count = column;
  return c;
}

}  // namespace detail

/// Parses extended XYZ (its first frame) from a stream. `path` only labels the error messages.
/// Bounded whatever the input: a line longer than detail::max_line_length, or a particle count
/// larger than the rest of a seekable stream can hold, is refused before anything is allocated
/// for it. Throws invalid_input naming the value and its line.
template <class S>
configuration_record<S> parse_extended_xyz(std::istream& stream, const std::string& path = "<stream>") {
  using detail::need_scalar;
  using detail::shown;
  using detail::throw_invalid;
  using std::isfinite;
  detail::line_reader in(stream, path);
  std::string line;
  long long n = -1;
  const bool have_first = in.next(line);
  const auto first = detail::split_words(line);
  if (!have_first || first.size() != 1 || !detail::parse_long(first[0], n) || n < 0)
    throw_invalid(path, ":1: first line '", shown(line), "' is not a particle count");
  if (!in.next(line)) throw_invalid(path, ": no comment line (truncated?)");
  detail::check_count_fits(n, "particle", 8, in, 1);  // "0 0 0 1\n": pos and radius only
  configuration_record<S> r;
  const auto pairs = detail::xyz_pairs(line, path);
  const auto value_of = [&](const std::string& key) -> std::optional<std::string> {
    std::optional<std::string> v;
    for (const auto& [k, value] : pairs)
      if (k == key) {
        if (v) throw_invalid(path, ":2: key ", key, " appears twice");
        v = value;
      }
    return v;
  };
  const auto lattice = value_of("Lattice");
  if (!lattice || lattice->empty()) throw_invalid(path, ":2: no Lattice=\"...\" on the comment line");
  if (const auto dim = value_of("dim")) {
    if (*dim != "2" && *dim != "3") throw_invalid(path, ":2: dim is '", shown(*dim), "'; it must be 2 or 3");
    r.dim = *dim == "2" ? 2 : 3;
  }
  if (auto s = value_of("sizes"); s && !s->empty()) {
    if (!detail::is_label(*s)) throw_invalid(path, ":2: sizes label '", shown(*s), "' is not a word of letters, digits, '_', '-' and '.'");
    r.sizes_label = *s;
  }
  const auto columns = detail::xyz_columns_of(value_of("Properties").value_or("species:S:1:pos:R:3:radius:R:1"), path);
  std::istringstream lat(*lattice);
  S h[9];
  for (int k = 0; k < 9; ++k) {
    std::string t;
    if (!(lat >> t)) throw_invalid(path, ":2: Lattice has fewer than 9 numbers");
    h[k] = need_scalar<S>(t, "lattice entry", path, 2);
  }
  if (std::string t; lat >> t) throw_invalid(path, ":2: Lattice \"", shown(*lattice), "\" has more than 9 numbers");
  // a = h[0..2], b = h[3..5], c = h[6..8]; jampack cells are diag(L) plus the shear tilt
  r.lengths = {h[0], h[4], r.dim == 3 ? h[8] : S(1)};
  r.tilt = r.dim == 3 ? h[6] : h[3];
  const bool other = r.dim == 3 ? (h[1] != 0 || h[2] != 0 || h[3] != 0 || h[5] != 0 || h[7] != 0)
                                : (h[1] != 0 || h[2] != 0 || h[5] != 0);
  if (other) throw_invalid(path, ":2: Lattice \"", shown(*lattice), "\" is not a box sheared along x only");
  for (int k = 0; k < r.dim; ++k)
    if (!(r.lengths[static_cast<std::size_t>(k)] > 0))
      throw_invalid(path, ":2: box length along axis ", k, " is ", r.lengths[static_cast<std::size_t>(k)], " in Lattice \"", shown(*lattice), "\"; it must be > 0");
  const auto lg = r.lengths[static_cast<std::size_t>(r.dim - 1)];
  if (auto s = value_of("strain"); s && !s->empty()) {
    r.strain = need_scalar<S>(*s, "strain", path, 2);
  } else {
    r.strain = r.tilt / lg;
  }
  try {
    detail::check_record_box(r);
  } catch (const invalid_input& e) {
    throw_invalid(path, ":2: ", e.what());
  }
  // particle lines: memory grows with the lines actually read
  const auto count = static_cast<std::size_t>(n);
  const auto dim = static_cast<std::size_t>(r.dim);
  for (std::size_t i = 0; i < count; ++i) {
    if (!in.next(line)) throw_invalid(path, ": file ends after ", i, " of ", n, " particles (truncated?)");
    const auto w = detail::split_words(line);
    const long long ln = in.line_number();
    if (w.size() != columns.count)
      throw_invalid(path, ":", ln, ": particle line has ", w.size(), " columns; the Properties give ", columns.count,
                    columns.count == 5 ? " (species x y z radius)" : "");
    long long t = 1;
    const bool typed = columns.species != detail::xyz_columns::none && detail::parse_long(w[columns.species], t) &&
                       t > 0 && t <= std::numeric_limits<int>::max();
    r.types.push_back(typed ? static_cast<int>(t) : 1);
    for (std::size_t k = 0; k < dim; ++k) r.coords.push_back(need_scalar<S>(w[columns.pos + k], "coordinate", path, ln));
    const S radius = need_scalar<S>(w[columns.radius], "radius", path, ln);
    if (!(radius > 0)) throw_invalid(path, ":", ln, ": radius is ", w[columns.radius], "; it must be > 0");
    if (!isfinite(S(2) * radius)) throw_invalid(path, ":", ln, ": radius is ", w[columns.radius], "; its diameter is not finite");
    r.diameters.push_back(S(2) * radius);
  }
  if (stream.bad()) throw_invalid("reading '", path, "' failed");
  try {
    check_record(r);
  } catch (const invalid_input& e) {
    throw_invalid(path, ": ", e.what());
  }
  return r;
}

/// Parses extended XYZ text; see the stream overload.
template <class S>
configuration_record<S> parse_extended_xyz(const std::string& text, const std::string& path = "<text>") {
  std::istringstream in(text);
  return parse_extended_xyz<S>(in, path);
}

/// Reads the first frame of an extended XYZ file, line by line.
template <class S>
configuration_record<S> read_extended_xyz(const std::string& path) {
  auto in = detail::open_input(path);
  return parse_extended_xyz<S>(in, path);
}

}  // namespace jampack
