#pragma once
// Shared plumbing of the jampack command-line programs: option parsing with clear errors,
// run-time dispatch onto compile-time scenes, and `key: value` summary lines.

#include <boost/program_options.hpp>
#include <jampack/jampack.hpp>

#include <cstdio>
#include <exception>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

namespace tools {

namespace po = boost::program_options;

/// Exit codes: 0 done, 1 the computation did not reach its goal (status says why), 2 bad input.
enum exit_code : int { exit_ok = 0, exit_failed = 1, exit_bad_input = 2 };

/// Parses argv; prints help and returns false on --help. Throws po::error on unknown or
/// malformed options (main turns that into exit 2 with the message).
inline bool parse(int argc, char** argv, const po::options_description& desc, po::variables_map& vm,
                  const std::string& usage) {
  po::store(po::command_line_parser(argc, argv).options(desc).run(), vm);
  if (vm.count("help")) {
    std::cout << usage << "\n\n" << desc << "\n";
    return false;
  }
  po::notify(vm);
  return true;
}

/// Runs a program body and maps failures onto exit codes with a one-line message on stderr.
inline int guarded(const char* program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const po::error& e) {
    std::cerr << program << ": " << e.what() << " (see --help)\n";
    return exit_bad_input;
  } catch (const jampack::invalid_input& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return exit_bad_input;
  } catch (const std::exception& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return exit_failed;
  }
}

/// One summary line `key: value`, full precision for scalars.
template <class T>
void summary(const std::string& key, const T& value) {
  std::ostringstream out;
  if constexpr (std::is_floating_point_v<T>) {
    out.precision(std::numeric_limits<double>::max_digits10);
    out << static_cast<double>(value);
  } else if constexpr (std::is_same_v<T, bool>) {
    out << (value ? "true" : "false");
  } else if constexpr (std::is_arithmetic_v<T> || std::is_convertible_v<T, std::string>) {
    out << value;
  } else {
    out.precision(std::numeric_limits<double>::max_digits10);
    out << static_cast<double>(value);
  }
  std::cout << key << ": " << out.str() << "\n";
}

/// Calls body.template operator()<Dim, S, Pot>() for the run-time choices.
template <class Body>
int dispatch(int dim, const std::string& precision, const std::string& potential, Body&& body) {
  auto by_potential = [&]<int Dim, class S>() -> int {
    if (potential == "harmonic") return body.template operator()<Dim, S, jampack::harmonic<S>>();
    if (potential == "hertzian") return body.template operator()<Dim, S, jampack::hertzian<S>>();
    jampack::detail::throw_invalid("--potential is '", potential, "'; choose harmonic or hertzian");
  };
  auto by_precision = [&]<int Dim>() -> int {
    if (precision == "double") return by_potential.template operator()<Dim, double>();
    if (precision == "long-double") return by_potential.template operator()<Dim, long double>();
    jampack::detail::throw_invalid("--precision is '", precision, "'; choose double or long-double");
  };
  if (dim == 2) return by_precision.template operator()<2>();
  if (dim == 3) return by_precision.template operator()<3>();
  jampack::detail::throw_invalid("--dim is ", dim, "; choose 2 or 3");
}

/// The scene every program uses: per-particle diameters (any size set), a Lees-Edwards box and
/// a Verlet list.
template <int Dim, class S, class Pot>
using program_scene = jampack::scene<Pot, jampack::polydisperse<S>, jampack::lees_edwards_box<Dim, S>,
                                     jampack::verlet_list<Dim, S>>;

template <int Dim, class S, class Pot>
program_scene<Dim, S, Pot> scene_from(const jampack::configuration_record<S>& r, S skin = S(0.1)) {
  return program_scene<Dim, S, Pot>(Pot{}, jampack::sizes_of(r), jampack::box_of<Dim>(r),
                                    jampack::verlet_list<Dim, S>(skin));
}

/// Calls body(scene) with the program scene for a record: two size classes (the packed kernel)
/// when its diameters take at most two values and the packed kernel can run for S and Pot, else
/// per-particle diameters. Both compute the same physics; scene.kernel_name() says which loop.
template <int Dim, class S, class Pot, class Body>
decltype(auto) with_scene(const jampack::configuration_record<S>& r, S skin, Body&& body) {
  using classed = jampack::scene<Pot, jampack::bidisperse<S>, jampack::lees_edwards_box<Dim, S>,
                                 jampack::verlet_list<Dim, S>>;
  if constexpr (classed::packed_kernel) {
    if (auto sizes = jampack::two_class_sizes_of(r))
      return body(classed(Pot{}, std::move(*sizes), jampack::box_of<Dim>(r), jampack::verlet_list<Dim, S>(skin)));
  }
  return body(scene_from<Dim, S, Pot>(r, skin));
}

/// Name of component (a, b) of a stress tensor, e.g. stress_xz.
inline std::string stress_key(int a, int b) {
  const char axis[] = {'x', 'y', 'z'};
  return std::string("stress_") + axis[a] + axis[b];
}

}  // namespace tools
