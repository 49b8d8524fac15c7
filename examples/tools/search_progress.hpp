#pragma once
// A progress line between the minimizations of a jamming search, a mechanical annealing or the
// isotropic compression of the equation of state:
// where the search stands (phi, the last classification, the step, the bracket, the counts),
// so that a search whose minimizations are each too short for the minimizer's own progress
// line still says what it is doing every few seconds (a Hertzian search near phi_J, say).

#include <jampack/jampack.hpp>

#include <cmath>
#include <cstdio>

namespace tools {

inline const char* phase_name(jampack::jamming_phase p) {
  switch (p) {
    case jampack::jamming_phase::start: return "start";
    case jampack::jamming_phase::bisect: return "bisect";
    case jampack::jamming_phase::compress: return "final compression";
    case jampack::jamming_phase::decompress: return "final decompression";
    case jampack::jamming_phase::done: return "done";
  }
  return "?";
}

template <class S>
void print_search_progress(std::FILE* out, int sample, double t, const jampack::jamming_state<S>& s) {
  const auto& r = s.result;
  std::fprintf(out,
               "[jampack-jam sample %d %.0fs] search %s: minimization %ld at phi %.9f %s, dphi %.2e, bracket [%.9f, %.9f], "
               "%ld force evaluations, %ld failed\n",
               sample, t, phase_name(s.phase), r.minimizations, double(s.phi), s.jammed ? "jammed" : "unjammed", double(s.dphi),
               double(s.last_unjammed), double(s.last_jammed), r.force_evaluations, r.failed_minimizations);
}

template <int Dim, class S>
void print_search_progress(std::FILE* out, int sample, double t, const jampack::annealing_state<Dim, S>& s) {
  switch (s.stage) {
    case jampack::annealing_stage::compress:
      std::fprintf(out, "[jampack-jam sample %d %.0fs] annealing: compression step %ld\n", sample, t, s.compression.steps);
      break;
    case jampack::annealing_stage::cycle:
      std::fprintf(out, "[jampack-jam sample %d %.0fs] annealing: cycle %ld, strain step %ld\n", sample, t, s.shear.cycle,
                   s.shear.step);
      break;
    default: print_search_progress(out, sample, t, s.search);
  }
}

/// The EOS stage: compression step k of `steps`, where it stands (phi, P, Z_NR), what it has cost.
template <class Record>
void print_eos_progress(std::FILE* out, int sample, double t, const Record& r, long steps, long evaluations) {
  std::fprintf(out,
               "[jampack-jam sample %d %.0fs] equation of state: step %ld of %ld at phi %.6f, P %.4e, Z_NR %.3f, max|f| %.2e (%s), "
               "%ld force evaluations\n",
               sample, t, long(r.step), steps, double(r.observed.phi), double(r.observed.pressure), double(r.observed.contacts.z_nr),
               double(r.relaxation.max_force), jampack::to_string(r.relaxation.status), evaluations);
}

}  // namespace tools
