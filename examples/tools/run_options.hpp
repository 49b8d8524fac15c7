#pragma once
// Options shared by the programs that relax configurations: where the start comes from
// (a file, or a fresh random packing), the minimizer, and the convergence criterion.

#include "cli.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace tools {

/// --input, or --sizes/--N/--phi/--seed; and the physics choices.
inline void add_start_options(po::options_description& desc, double default_phi = 0.66) {
  desc.add_options()
      ("input", po::value<std::string>(), "start from this configuration (.data LAMMPS, .xyz extended XYZ)")
      ("sizes", po::value<std::string>()->default_value("bd"), "without --input: mono | bd | pd")
      ("N", po::value<int>()->default_value(500), "without --input: number of particles")
      ("phi", po::value<double>()->default_value(default_phi), "without --input: packing fraction")
      ("seed", po::value<std::uint64_t>()->default_value(1), "without --input: random seed")
      ("dim", po::value<int>()->default_value(3), "without --input: dimension (2 or 3)")
      ("potential", po::value<std::string>()->default_value("harmonic"), "harmonic | hertzian")
      ("precision", po::value<std::string>()->default_value("double"), "double | long-double")
      ("skin", po::value<double>()->default_value(0.1), "Verlet-list skin (length units)");
}

inline void add_minimizer_options(po::options_description& desc) {
  desc.add_options()
      ("minimizer", po::value<std::string>()->default_value("cg"), "fire | fire2 | cg")
      ("ftol", po::value<double>()->default_value(1e-14), "force tolerance")
      ("criterion", po::value<std::string>()->default_value("max-force"),
       "max-force (every component below ftol: the paper's CG) | balanced (more than 99.5% of "
       "particles with |f| <= ftol: the paper's FIRE)")
      ("max-iterations", po::value<long>()->default_value(1000000), "iteration limit of one minimization");
}

/// The convergence criterion chosen at run time (one type, so the programs instantiate each
/// minimizer once).
struct runtime_convergence {
  bool balanced = false;
  double ftol = 1e-14;
  double fraction = 0.995;
  double balance_threshold() const noexcept { return ftol; }
  template <class O>
  bool operator()(const O& o) const {
    return balanced ? jampack::balanced_fraction_above{ftol, fraction}(o) : jampack::max_force_below{ftol}(o);
  }
};

inline runtime_convergence convergence_from(const po::variables_map& vm) {
  runtime_convergence c;
  const auto& crit = vm["criterion"].as<std::string>();
  if (crit == "balanced") c.balanced = true;
  else if (crit != "max-force") jampack::detail::throw_invalid("--criterion is '", crit, "'; choose max-force or balanced");
  c.ftol = vm["ftol"].as<double>();
  if (!(c.ftol > 0)) jampack::detail::throw_invalid("--ftol is ", c.ftol, "; it must be > 0");
  if (vm["max-iterations"].as<long>() <= 0)
    jampack::detail::throw_invalid("--max-iterations is ", vm["max-iterations"].as<long>(), "; it must be > 0");
  return c;
}

/// Calls body(minimizer) with the minimizer named by --minimizer.
template <class Body>
int with_minimizer(const po::variables_map& vm, Body&& body) {
  const auto& name = vm["minimizer"].as<std::string>();
  const long it = vm["max-iterations"].as<long>();
  if (name == "fire") { jampack::fire_parameters p; p.max_iterations = it; jampack::fire m(p); return body(m); }
  if (name == "fire2") { jampack::fire2_parameters p; p.max_iterations = it; jampack::fire2 m(p); return body(m); }
  if (name == "cg") { jampack::cg_parameters p; p.max_iterations = it; jampack::conjugate_gradient m(p); return body(m); }
  jampack::detail::throw_invalid("--minimizer is '", name, "'; choose fire, fire2 or cg");
}

/// The start configuration in scalar S: the file named by --input, or a random packing.
template <class S>
jampack::configuration_record<S> start_record(const po::variables_map& vm) {
  using namespace jampack;
  if (vm.count("input")) return read_configuration<S>(vm["input"].as<std::string>());
  const int n = vm["N"].as<int>();
  const double phi = vm["phi"].as<double>();
  const int dim = vm["dim"].as<int>();
  const auto seed = vm["seed"].as<std::uint64_t>();
  const auto& sizes = vm["sizes"].as<std::string>();
  if (n < 2) detail::throw_invalid("--N is ", n, "; a packing needs N >= 2");
  if (!(phi > 0 && phi < 1)) detail::throw_invalid("--phi is ", phi, "; it must lie in (0, 1)");
  if (dim != 2 && dim != 3) detail::throw_invalid("--dim is ", dim, "; choose 2 or 3");
  auto make = [&]<int Dim>(auto sz) {
    auto p = random_packing<lees_edwards_box<Dim, S>>(std::move(sz), n, S(phi), seed);
    return make_record(p.box, p.sizes, p.x);
  };
  auto by_dim = [&](auto sz) { return dim == 2 ? make.template operator()<2>(sz) : make.template operator()<3>(sz); };
  if (sizes == "mono") return by_dim(monodisperse<S>{});
  if (sizes == "bd") return by_dim(bidisperse<S>(n));
  if (sizes == "pd") return by_dim(paper_polydisperse<S>(n, seed ^ 0x5eedULL));
  detail::throw_invalid("--sizes is '", sizes, "'; choose mono, bd or pd");
}

/// Dimension of the start without reading it twice in full: the file's header, or --dim.
inline int start_dimension(const po::variables_map& vm) {
  if (!vm.count("input")) return vm["dim"].as<int>();
  return jampack::read_configuration<double>(vm["input"].as<std::string>()).dim;
}

/// A CSV file written under a temporary name and moved into place by finish(), so a reader
/// never sees a half-written file under the final name (a crash leaves only the .partial).
class csv_file {
 public:
  csv_file() = default;
  explicit csv_file(const std::string& path) : m_path(path), m_tmp(path + ".jampack-partial"), m_out(m_tmp) {
    if (!m_out) jampack::detail::throw_invalid("cannot open '", m_tmp, "' for writing");
    m_out.precision(17);
  }
  bool active() const noexcept { return !m_path.empty(); }
  std::ofstream& stream() noexcept { return m_out; }
  void finish() {
    if (!active()) return;
    m_out.close();
    std::filesystem::rename(m_tmp, m_path);
    m_path.clear();
  }

 private:
  std::string m_path, m_tmp;
  std::ofstream m_out;
};

/// Progress on stderr at most every few seconds.
class progress_line {
 public:
  explicit progress_line(double every_s = 5) : m_every(every_s), m_last(clock::now()), m_t0(m_last) {}
  template <class F>
  void maybe(F&& print) {
    const auto now = clock::now();
    if (std::chrono::duration<double>(now - m_last).count() >= m_every) {
      m_last = now;
      print(std::chrono::duration<double>(now - m_t0).count());
    }
  }
  double elapsed() const { return std::chrono::duration<double>(clock::now() - m_t0).count(); }

 private:
  using clock = std::chrono::steady_clock;
  double m_every;
  clock::time_point m_last, m_t0;
};

}  // namespace tools
