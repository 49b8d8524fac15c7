#pragma once
// One sample of jampack-jam: what it found (the search, the annealing, the equation of state),
// the stage it reached, and how that goes into and out of its checkpoint, so that a resumed
// sample continues where the interrupted one stood.

#include "checkpointing.hpp"
#include "thermal_start.hpp"

#include <algorithm>
#include <optional>
#include <string>

namespace tools {

/// The stages of a sample, in order: the search (after the preparation), the annealing, the
/// equation of state, done. Only the first two are resumable inside.
enum class sample_stage { search, anneal, eos, done };

template <int Dim, class S>
struct sample_result {
  sample_stage stage = sample_stage::search;
  jampack::jamming_state<S> search;                 // its result is the sample's phi_J
  jampack::annealing_state<Dim, S> annealing;       // with --anneal-phi
  std::optional<jampack::annealing_result<S>> anneal;
  double mc_acceptance = NAN;
  std::optional<thermal_report> hs;                 // with --prepare thermal | swap
  long force_evals = 0;                             // of the stages done
  std::string status = "converged";
  std::string eos_rows;
  const jampack::jamming_result<S>& jamming() const { return search.result; }
};

/// Everything of a sample's result (not its scene) into a checkpoint, and back.
template <int Dim, class S>
void save_sample_result(jampack::checkpoint& cp, const sample_result<Dim, S>& r) {
  cp.put_value("stage", long(r.stage));
  jampack::save_state(cp, "search", r.search);
  jampack::save_state(cp, "annealing", r.annealing);
  cp.put_value("annealed", r.anneal.has_value());
  cp.put_value("mc_acceptance", r.mc_acceptance);
  cp.put_value("force_evals", r.force_evals);
  cp.put("status", r.status);
  cp.put("eos_rows", r.eos_rows);
  cp.put_value("hs", r.hs.has_value());
  if (!r.hs) return;
  const auto& h = *r.hs;
  for (auto [key, v] : {std::pair{"hs_phi", h.phi}, {"hs_beta_p", h.beta_p_over_rho}, {"hs_beta_p_error", h.beta_p_error},
                        {"hs_first_half", h.first_half}, {"hs_first_half_error", h.first_half_error}, {"hs_swap_acceptance", h.swap_acceptance}})
    cp.put_value(key, v);
  cp.put_value("hs_collisions", h.collisions);
  cp.put_value("hs_swap_sweeps", h.swap_sweeps);
  cp.put_value("hs_rungs", h.rungs);
  cp.put("hs_status", h.status);
}
template <int Dim, class S>
void load_sample_result(const jampack::checkpoint& cp, sample_result<Dim, S>& r) {
  const long stage = cp.get<long>("stage");
  if (stage < 0 || stage > long(sample_stage::done)) jampack::detail::throw_invalid("checkpoint '", cp.source(), "': stage ", stage);
  r.stage = sample_stage(stage);
  jampack::load_state(cp, "search", r.search);
  jampack::load_state(cp, "annealing", r.annealing);
  if (cp.get<bool>("annealed")) r.anneal = r.annealing.result;
  r.mc_acceptance = cp.get<double>("mc_acceptance");
  r.force_evals = cp.get<long>("force_evals");
  r.status = cp.raw("status");
  r.eos_rows = cp.raw("eos_rows");
  if (!cp.get<bool>("hs")) return;
  auto& h = r.hs.emplace();
  for (auto [key, v] : {std::pair{"hs_phi", &h.phi}, {"hs_beta_p", &h.beta_p_over_rho}, {"hs_beta_p_error", &h.beta_p_error},
                        {"hs_first_half", &h.first_half}, {"hs_first_half_error", &h.first_half_error}, {"hs_swap_acceptance", &h.swap_acceptance}})
    *v = cp.get<double>(key);
  h.collisions = cp.get<long>("hs_collisions");
  if (cp.has("hs_rungs")) {  // absent from checkpoints made before the compression ladder
    h.swap_sweeps = cp.get<double>("hs_swap_sweeps");
    h.rungs = cp.get<long>("hs_rungs");
  }
  h.status = cp.raw("hs_status");
}

/// Everything of a sample and its scene into a checkpoint, and back.
template <int Dim, class S, class Scene>
void save_sample(jampack::checkpoint& cp, const sample_result<Dim, S>& r, const Scene& scene, const typename Scene::positions_type& x) {
  jampack::save_scene(cp, "scene", scene, x);
  save_sample_result(cp, r);
}
template <int Dim, class S, class Scene>
void load_sample(const jampack::checkpoint& cp, sample_result<Dim, S>& r, Scene& scene, typename Scene::positions_type& x) {
  jampack::load_scene(cp, "scene", scene, x);
  load_sample_result(cp, r);
}

/// A sample's result as exact text and back (a checkpoint's text without the scene: hexfloat
/// scalars under a checksum): how it crosses MPI ranks (run_samples_mpi).
template <int Dim, class S>
std::string encode_sample(const sample_result<Dim, S>& r) {
  jampack::checkpoint cp;
  save_sample_result(cp, r);
  return cp.text();
}
template <int Dim, class S>
sample_result<Dim, S> decode_sample(const std::string& text) {
  sample_result<Dim, S> r;
  load_sample_result(jampack::checkpoint::parse(text, "(a sample's result from another rank)"), r);
  return r;
}

/// The file named by option `key` for sample k (_k inserted when --samples > 1).
inline std::string sample_file(const po::variables_map& vm, const std::string& key, int k) {
  return jampack::sample_path(vm[key].as<std::string>(), k, vm["samples"].as<int>());
}

/// True when a signal stopped some sample (a signal after the last sample ended stops nothing).
template <class Outcomes>
bool interrupted_any(const Outcomes& results) {
  return interrupt_requested() && std::any_of(results.begin(), results.end(), [](const auto& r) { return !r.ok(); });
}

/// The summary of a run stopped by a signal: which samples were done; exit_interrupted.
template <class Outcomes>
int interrupted_summary(const Outcomes& results) {
  for (std::size_t k = 0; k < results.size(); ++k)
    summary("sample_" + std::to_string(k) + "_status", results[k].ok() ? "done" : "interrupted");
  summary("status", "interrupted");
  return exit_interrupted;
}

/// The summary lines of sample k.
template <int Dim, class S>
void sample_summary(const sample_result<Dim, S>& r, double wall_s, int k) {
  const std::string p = "sample_" + std::to_string(k) + "_";
  auto emit = [](const std::string& key, const auto& v) { summary(key, v); };
  summarize(r.jamming(), p, emit);
  if (!std::isnan(r.mc_acceptance)) summary(p + "mc_acceptance", r.mc_acceptance);
  if (r.hs) thermal_summary(*r.hs, p);
  if (r.anneal) summarize(*r.anneal, p, emit);
  summary(p + "wall_s", wall_s);
  summary(p + "status", r.status);
}

}  // namespace tools
