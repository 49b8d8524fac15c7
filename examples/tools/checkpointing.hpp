#pragma once
// Checkpoints and signals of the long-running programs (jampack-jam, jampack-shear):
// --checkpoint FILE written every --checkpoint-every seconds (or --checkpoint-every-steps
// protocol steps) between two minimizations, --resume FILE to continue bit for bit, and
// SIGINT/SIGTERM: the run writes its checkpoint at the next step, prints its summary with
// status `interrupted` and exits with exit_interrupted; no output file is written half-way.

#include "run_options.hpp"

#include <algorithm>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tools {

/// Exit status of a run stopped by SIGINT or SIGTERM (after its checkpoint and summary).
inline constexpr int exit_interrupted = 3;

namespace detail {
inline volatile std::sig_atomic_t interrupt_signal = 0;
extern "C" inline void on_interrupt(int sig) { interrupt_signal = sig; }
}  // namespace detail

/// SIGINT and SIGTERM from now on only set a flag that the checkpoint hooks read.
inline void catch_interrupts() {
  std::signal(SIGINT, detail::on_interrupt);
  std::signal(SIGTERM, detail::on_interrupt);
}
inline bool interrupt_requested() { return detail::interrupt_signal != 0; }

/// Thrown by a hook after it wrote the checkpoint of an interrupted run.
struct interrupted : std::runtime_error {
  interrupted() : std::runtime_error("interrupted by a signal") {}
};

inline void add_checkpoint_options(po::options_description& desc) {
  desc.add_options()
      ("checkpoint", po::value<std::string>(), "write a checkpoint to this file (_k inserted per sample when --samples > 1)")
      ("checkpoint-every", po::value<double>()->default_value(600), "checkpoint interval in seconds of wall time")
      ("checkpoint-every-steps", po::value<long>()->default_value(0), "also every this many protocol steps (0: by time only)")
      ("resume", po::value<std::string>(), "continue the run saved in this checkpoint (same options; outputs bit-identical)");
}

inline void check_checkpoint_options(const po::variables_map& vm) {
  require<double>(vm, "checkpoint-every", [](double s) { return s >= 0 && std::isfinite(s); }, "it must be finite and >= 0 (seconds)");
  require<long>(vm, "checkpoint-every-steps", [](long n) { return n >= 0; }, "it must be >= 0");
  catch_interrupts();
}

/// Runs body(); true if a hook stopped it after a signal (interrupted), false if it ran through.
template <class Body>
bool run_interruptible(Body&& body) {
  try {
    body();
    return false;
  } catch (const interrupted&) {
    return true;
  }
}

/// The shortest decimal that reads back as v (0.7, not 0.69999999999999996).
inline std::string shortest(double v) {
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  return std::string(buf, end);
}

/// The options that make the numbers: every option given or defaulted, but where files go
/// (the start file's content is the header's fingerprint), thread counts and the checkpoints'
/// own. A checkpoint records them; a resume must match.
inline std::vector<std::pair<std::string, std::string>> key_options(const po::variables_map& vm) {
  static const char* const ignored[] = {"checkpoint", "checkpoint-every", "checkpoint-every-steps", "resume", "threads",
                                        "input", "csv", "output", "output-annealed", "quiet", "help"};
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [key, v] : vm) {
    if (std::find(std::begin(ignored), std::end(ignored), key) != std::end(ignored)) continue;
    std::ostringstream text;
    const auto& a = v.value();
    if (const auto* s = boost::any_cast<std::string>(&a)) text << *s;
    else if (const auto* d = boost::any_cast<double>(&a)) text << shortest(*d);
    else if (const auto* i = boost::any_cast<int>(&a)) text << *i;
    else if (const auto* l = boost::any_cast<long>(&a)) text << *l;
    else if (const auto* u = boost::any_cast<std::uint64_t>(&a)) text << *u;
    else if (const auto* b = boost::any_cast<bool>(&a)) text << (*b ? "true" : "false");
    else text << "(unprintable)";
    out.emplace_back("option." + key, text.str());
  }
  return out;
}

/// FNV-1a of a start record's exact text: a resume from another input file is refused.
template <class S>
std::string record_fingerprint(const jampack::configuration_record<S>& r) {
  jampack::checkpoint cp;
  cp.put_scalars("l", r.lengths.data(), 3);
  cp.put_value("s", r.strain);
  cp.put_scalars("x", r.coords.data(), r.coords.size());
  cp.put_scalars("d", r.diameters.data(), r.diameters.size());
  return jampack::detail::hex64(jampack::detail::fnv1a(cp.text()));
}

/// The checkpoint of one run (one sample of jampack-jam): its header, where it goes, when.
class run_checkpoint {
 public:
  /// header: what a resume must match (program, protocol, N, dim, scalar, options, start).
  run_checkpoint(const po::variables_map& vm, std::vector<std::pair<std::string, std::string>> header, int k = 0, int samples = 1)
      : m_header(std::move(header)),
        m_schedule(vm["checkpoint-every"].as<double>(), vm["checkpoint-every-steps"].as<long>()), m_samples(samples) {
    if (vm.count("checkpoint")) m_path = jampack::sample_path(vm["checkpoint"].as<std::string>(), k, samples);
    if (vm.count("resume")) m_resume = jampack::sample_path(vm["resume"].as<std::string>(), k, samples);
  }

  /// The checkpoint to resume from, checked against this run's header; none without --resume.
  std::optional<jampack::checkpoint> resume() const {
    if (m_resume.empty()) return std::nullopt;
    if (m_samples > 1 && !std::filesystem::exists(m_resume)) {  // a sample that had not begun when the run stopped
      std::fprintf(stderr, "jampack: no checkpoint '%s': this sample starts from the beginning\n", m_resume.c_str());
      return std::nullopt;
    }
    auto cp = jampack::read_checkpoint(m_resume);
    cp.require(m_header);
    for (const auto& key : cp.keys()) {
      const bool here = std::any_of(m_header.begin(), m_header.end(), [&](const auto& h) { return h.first == key; });
      if (key.rfind("option.", 0) == 0 && !here)
        jampack::detail::throw_invalid("checkpoint '", m_resume, "' is for ", key, " = ", cp.raw(key), "; this run has no --", key.substr(7));
    }
    return cp;
  }

  /// A protocol step: when due (or when a signal came) save(checkpoint&) fills a checkpoint that
  /// is written atomically; after a signal, throws interrupted.
  template <class Save>
  void step(Save&& save) {
    const bool stop = interrupt_requested();
    if (stop || m_schedule.due()) write(save);
    if (stop) throw interrupted();
  }
  /// Writes now (the end of a run: a resume then has nothing left to do).
  template <class Save>
  void write(Save&& save) {
    if (m_path.empty()) return;
    jampack::checkpoint cp;
    for (const auto& [key, value] : m_header) cp.put(key, value);
    save(cp);
    jampack::write_checkpoint(m_path, cp);
  }

 private:
  std::vector<std::pair<std::string, std::string>> m_header;
  jampack::checkpoint_schedule m_schedule;
  int m_samples;
  std::string m_path, m_resume;
};

/// The header of a run: program, protocol, the start's size, dimension, scalar and fingerprint,
/// and the key options.
template <int Dim, class S>
std::vector<std::pair<std::string, std::string>> run_header(const po::variables_map& vm, const std::string& program,
                                                            const std::string& protocol, const jampack::configuration_record<S>& start) {
  std::vector<std::pair<std::string, std::string>> h = {{"program", program},
                                                         {"protocol", protocol},
                                                         {"N", std::to_string(start.size())},
                                                         {"dim", std::to_string(Dim)},
                                                         {"scalar", jampack::scalar_name<S>()},
                                                         {"start", record_fingerprint(start)}};
  for (auto& o : key_options(vm)) h.push_back(std::move(o));
  return h;
}

}  // namespace tools
