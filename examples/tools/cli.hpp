#pragma once
// Shared plumbing of the jampack command-line programs: option parsing with clear errors,
// run-time dispatch onto compile-time scenes, and `key: value` summary lines. The physics and
// every run-time choice (sizes, minimizer, criterion, scene layout) come from the library.

#include <boost/program_options.hpp>
#include <jampack/jampack.hpp>
#ifdef JAMPACK_HAS_QUAD
#include <jampack/core/quad.hpp>
#endif

#include <cmath>
#include <exception>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include <unistd.h>

namespace tools {

namespace po = boost::program_options;

/// Exit codes: 0 done, 1 the computation did not reach its goal (status says why), 2 bad input.
enum exit_code : int { exit_ok = 0, exit_failed = 1, exit_bad_input = 2 };

/// Boost.Program_options 1.74 builds its error messages by replacing placeholders such as
/// %canonical_option% in a loop that never ends when the replacement holds the placeholder
/// again: `--%canonical_option%` hung every program (found by fuzz/fuzz_options.cpp). An
/// argument with a %name% of lower-case letters and underscores is refused before parsing.
inline void refuse_placeholders(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    for (auto p = a.find('%'); p != std::string::npos;) {
      const auto q = a.find('%', p + 1);
      if (q == std::string::npos) break;
      const auto name = a.substr(p + 1, q - p - 1);
      if (!name.empty() && name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string::npos)
        jampack::detail::throw_invalid("command-line argument ", i, " ('", a, "') holds '%", name,
                                       "%', which the option parser cannot report; remove the '%' signs");
      p = q;
    }
  }
}

/// Parses argv; prints help and returns false on --help. Throws po::error on unknown or
/// malformed options (main turns that into exit 2 with the message).
inline bool parse(int argc, char** argv, const po::options_description& desc, po::variables_map& vm,
                  const std::string& usage) {
  refuse_placeholders(argc, argv);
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

/// Option `key` (if given) must satisfy ok(value); else invalid_input "--key is value; why".
template <class T, class Ok>
void require(const po::variables_map& vm, const std::string& key, Ok&& ok, const std::string& why) {
  if (vm.count(key) && !ok(vm[key].as<T>())) jampack::detail::throw_invalid("--", key, " is ", vm[key].as<T>(), "; ", why);
}
/// Option `key` must be one of the names that valid(name) accepts; else "--key is 'name'; choose ...".
template <class Valid>
void require_name(const po::variables_map& vm, const std::string& key, Valid&& valid, const std::string& choices) {
  const auto& name = vm[key].as<std::string>();
  if (!valid(name)) jampack::detail::throw_invalid("--", key, " is '", name, "'; choose ", choices);
}
inline bool in_unit_interval(double v) { return v > 0 && v < 1; }

/// Bytes a relaxation holds per particle, measured (positions, forces, the minimizer's vectors,
/// the Verlet list; docs/performance.md), with a margin.
inline constexpr double bytes_per_particle = 1000;

/// Refuses, before allocating, a particle count whose run would not fit in this machine's memory.
inline void check_memory_for(long long n, const std::string& option = "--N") {
  const double pages = double(sysconf(_SC_PHYS_PAGES)), page = double(sysconf(_SC_PAGE_SIZE));
  const double need = double(n) * bytes_per_particle, have = pages * page;
  if (pages > 0 && page > 0 && need > have)
    jampack::detail::throw_invalid(option, " is ", n, ": that needs about ", need / 1e9, " GB (", bytes_per_particle,
                                   " bytes a particle) and this machine has ", have / 1e9, " GB of memory");
}

namespace detail {
inline std::string summary_prefix;  // set by summary_prefix_scope, read by summary
}

/// While alive, every summary key gets `prefix` in front (`sample_3_` + `phi`): one sample's
/// lines of a run over several samples come from the same code as a single run's.
class summary_prefix_scope {
 public:
  explicit summary_prefix_scope(std::string prefix) : m_old(std::exchange(detail::summary_prefix, std::move(prefix))) {}
  ~summary_prefix_scope() { detail::summary_prefix = std::move(m_old); }
  summary_prefix_scope(const summary_prefix_scope&) = delete;
  summary_prefix_scope& operator=(const summary_prefix_scope&) = delete;

 private:
  std::string m_old;
};

/// One summary line `key: value`, full precision for scalars.
template <class T>
void summary(const std::string& key, const T& value) {
  std::ostringstream out;
  out.precision(std::numeric_limits<double>::max_digits10);
  if constexpr (std::is_same_v<T, bool>) out << (value ? "true" : "false");
  else if constexpr (std::is_integral_v<T> || std::is_convertible_v<T, std::string>) out << value;
  else out << static_cast<double>(value);
  std::cout << detail::summary_prefix << key << ": " << out.str() << "\n";
}

/// The scalars --precision offers. Quad (a build with JAMPACK_QUAD) runs the harmonic potential
/// only, except in the programs built with JAMPACK_QUAD_EVERY_POTENTIAL (jampack-shear and
/// jampack-measure, the near-jamming route of docs/stability.md): each potential in quad adds
/// two more instantiations of a program's whole body (2D, 3D) in software arithmetic, the
/// slowest part of the programs' build.
#if defined(JAMPACK_HAS_QUAD) && defined(JAMPACK_QUAD_EVERY_POTENTIAL)
inline constexpr const char* precision_choices = "double | long-double | quad";
#elif defined(JAMPACK_HAS_QUAD)
inline constexpr const char* precision_choices = "double | long-double | quad (quad: harmonic only)";
#else
inline constexpr const char* precision_choices = "double | long-double (quad: a build with JAMPACK_QUAD)";
#endif

/// --precision and --potential name choices this build has (dispatch checks them again, with
/// the combination quad + hertzian); a check before any file is read.
inline void check_precision_and_potential(const po::variables_map& vm) {
  require_name(vm, "precision", [](const std::string& p) {
#ifdef JAMPACK_HAS_QUAD
    if (p == "quad") return true;
#endif
    return p == "double" || p == "long-double"; }, precision_choices);
  require_name(vm, "potential", [](const std::string& p) { return p == "harmonic" || p == "hertzian"; }, "harmonic or hertzian");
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
#ifdef JAMPACK_HAS_QUAD
    if (precision == "quad") {
#ifdef JAMPACK_QUAD_EVERY_POTENTIAL
      return by_potential.template operator()<Dim, jampack::quad>();
#else
      if (potential != "harmonic")
        jampack::detail::throw_invalid("--potential is '", potential, "'; --precision quad runs the harmonic potential only");
      return body.template operator()<Dim, jampack::quad, jampack::harmonic<jampack::quad>>();
#endif
    }
#endif
    jampack::detail::throw_invalid("--precision is '", precision, "'; choose ", precision_choices);
  };
  if (dim == 2) return by_precision.template operator()<2>();
  if (dim == 3) return by_precision.template operator()<3>();
  jampack::detail::throw_invalid("--dim is ", dim, "; choose 2 or 3");
}

/// Name of component (a, b) of a stress tensor, e.g. stress_xz.
inline std::string stress_key(int a, int b) {
  const char axis[] = {'x', 'y', 'z'};
  return std::string("stress_") + axis[a] + axis[b];
}

}  // namespace tools
