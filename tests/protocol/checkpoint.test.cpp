// Checkpoints (io/checkpoint.hpp, protocol/checkpoint.hpp):
// - the file keeps every bit of a scalar (double and long double: -0, the smallest subnormal,
//   1/3, inf, the largest finite value) and of positions, and refuses a file cut short at any
//   byte, one byte changed, another format version, and a header that differs (message names
//   the key, the value found and the value expected);
// - a jamming search, a cyclic shear at constant volume, a uniform shear at constant pressure
//   and a mechanical annealing (compression, cycles, search) stopped at a checkpoint and continued in a fresh scene made from
//   the same start (and stopped again at once, before any minimization, and continued again)
//   give the same bits as the run that never stopped: positions, box, result;
// - the neighbor list is part of the state: restored, its pairs are the interrupted run's, and
//   a checkpoint taken again before the list is rebuilt still holds it (a resumed run that is
//   checkpointed and killed before its first evaluation).

#include <doctest/doctest.h>

#include "support/packings.hpp"

#include <cmath>
#include <limits>
#include <string>

using namespace jt;

namespace {

struct stop_here {};  // thrown by a hook after saving: the "kill" of these tests

template <class S>
packing<S> start_packing() {
  auto p = random_bd_packing<S>(48, S(0.62), 11);
  conjugate_gradient minimizer;
  REQUIRE(relax(p.scene, p.x, minimizer, max_force_below{force_tolerance<S>()}).relaxation.converged());
  return p;
}

/// Runs `protocol(scene, x, state, hook)` from a fresh start with a hook that saves scene and
/// state at its call `stops[0]` and stops; continues from that checkpoint's text in a fresh
/// start, stopped again at its call stops[1], and so on; the last run finishes. Returns the
/// finished packing and state.
template <class S, class State, class Protocol>
std::pair<packing<S>, State> stopped_and_resumed(Protocol&& protocol, std::vector<long> stops) {
  std::string text;
  for (const long stop_at : stops) {
    auto p = start_packing<S>();
    State st;
    if (!text.empty()) {
      const auto cp = checkpoint::parse(text, "resume");
      load_scene(cp, "scene", p.scene, p.x);
      load_state(cp, "state", st);
    }
    long calls = 0;
    auto hook = [&](const auto&) {
      if (++calls < stop_at) return;
      checkpoint cp;
      save_scene(cp, "scene", p.scene, p.x);
      save_state(cp, "state", st);
      text = cp.text();
      throw stop_here{};
    };
    CHECK_THROWS_AS(protocol(p.scene, p.x, st, hook), stop_here);
  }
  auto q = start_packing<S>();
  State st;
  const auto cp = checkpoint::parse(text, "resume");
  load_scene(cp, "scene", q.scene, q.x);
  load_state(cp, "state", st);
  (void)protocol(q.scene, q.x, st, null_observer{});
  return {std::move(q), std::move(st)};
}

template <class S, class State, class Protocol>
std::pair<packing<S>, State> uninterrupted(Protocol&& protocol) {
  auto p = start_packing<S>();
  State st;
  (void)protocol(p.scene, p.x, st, null_observer{});
  return {std::move(p), std::move(st)};
}

template <class S>
void check_same_packing(const packing<S>& a, const packing<S>& b) {
  CHECK((a.x.array() == b.x.array()).all());
  CHECK((a.scene.box().lengths().array() == b.scene.box().lengths().array()).all());
  CHECK(a.scene.box().strain() == b.scene.box().strain());
}

/// The bits of every field of a state, as the checkpoint writes them.
template <class T>
std::string bits(const T& state) {
  checkpoint cp;
  save_state(cp, "s", state);
  return cp.text();
}

}  // namespace

TEST_CASE_TEMPLATE("a checkpoint keeps every bit of its scalars and positions", S, double, long double) {
  const S values[] = {S(-0.0), std::numeric_limits<S>::denorm_min(), S(1) / S(3), std::numeric_limits<S>::infinity(),
                      std::numeric_limits<S>::max(), S(-2.5e-300)};
  checkpoint cp;
  cp.put_scalars("v", values, std::size(values));
  cp.put_value("one", S(1) / S(3));
  cp.put_value("count", -42L);
  cp.put_value("flag", true);
  cp.put("text", "two\nlines with spaces\n");
  const auto back = checkpoint::parse(cp.text(), "t");
  const auto v = back.get_scalars<S>("v", std::size(values));
  for (std::size_t k = 0; k < std::size(values); ++k) {
    CHECK(v[k] == values[k]);
    CHECK(std::signbit(v[k]) == std::signbit(values[k]));
  }
  CHECK(back.get<S>("one") == S(1) / S(3));
  CHECK(back.get<long>("count") == -42);
  CHECK(back.get<bool>("flag"));
  CHECK(back.raw("text") == "two\nlines with spaces\n");
  CHECK_THROWS_WITH_AS((void)back.get_scalars<S>("v", 5), doctest::Contains("holds 6 values of 'v', not 5"), invalid_input);
  CHECK_THROWS_WITH_AS((void)back.raw("w"), doctest::Contains("has no value 'w'"), invalid_input);
  // positions and box of a packing survive to the bit
  auto p = random_bd_packing<S>(16, S(0.5), 3);
  p.scene.box().set_strain(S(0.1234567));
  checkpoint sc;
  save_scene(sc, "scene", p.scene, p.x);
  auto q = random_bd_packing<S>(16, S(0.3), 4);
  load_scene(checkpoint::parse(sc.text(), "t"), "scene", q.scene, q.x);
  check_same_packing(p, q);
  CHECK(q.scene.box().tilt() == p.scene.box().tilt());
  auto small = random_bd_packing<S>(8, S(0.5), 3);
  CHECK_THROWS_WITH_AS(load_scene(checkpoint::parse(sc.text(), "t"), "scene", small.scene, small.x),
                       doctest::Contains("holds 16 particles; this run has 8"), invalid_input);
}

TEST_CASE("a cut, changed, other-version or mismatched checkpoint is refused, with what differs") {
  checkpoint cp;
  cp.put("program", "jampack-test");
  cp.put("N", "64");
  cp.put_value("phi", 0.64);
  const std::string text = cp.text();
  for (std::size_t cut = 0; cut < text.size(); ++cut) {
    CAPTURE(cut);
    CHECK_THROWS_AS((void)checkpoint::parse(text.substr(0, cut), "f"), invalid_input);
  }
  CHECK_THROWS_WITH_AS((void)checkpoint::parse(text.substr(0, text.size() - 1), "f"), doctest::Contains("'f' is truncated"),
                       invalid_input);
  for (std::size_t at = 21; at < text.size() - 27; ++at) {  // any byte after the version line, before the checksum
    std::string bad = text;
    bad[at] = bad[at] == 'x' ? 'y' : 'x';
    CAPTURE(at);
    CHECK_THROWS_WITH_AS((void)checkpoint::parse(bad, "f"), doctest::Contains("corrupt"), invalid_input);
  }
  std::string other = text;
  other.replace(0, 20, "jampack-checkpoint 9");
  CHECK_THROWS_WITH_AS((void)checkpoint::parse(other, "f"), doctest::Contains("format version 9; this jampack reads version 1"),
                       invalid_input);
  CHECK_THROWS_WITH_AS((void)checkpoint::parse("N 64\n", "f"), doctest::Contains("not a jampack checkpoint"), invalid_input);
  const auto back = checkpoint::parse(text, "f");
  CHECK_NOTHROW(back.require({{"program", "jampack-test"}, {"N", "64"}}));
  CHECK_THROWS_WITH_AS(back.require({{"program", "jampack-test"}, {"N", "128"}}),
                       doctest::Contains("checkpoint 'f' is for N = 64; this run has N = 128"), invalid_input);
  CHECK_THROWS_WITH_AS(back.require({{"dim", "3"}}), doctest::Contains("does not record dim"), invalid_input);
}

TEST_CASE("a jamming search stopped at a checkpoint and resumed gives the uninterrupted search's bits") {
  using S = double;
  const conjugate_gradient minimizer;
  const max_force_below conv{1e-13};
  jamming_parameters jp;
  jp.dphi_min = 2e-5;
  jp.final_compress_step = 1e-4;
  jp.final_compress_energy = 1e-9;
  jp.final_decompress_step = 2e-5;
  auto search = [&](auto& scene, auto& x, jamming_state<S>& st, auto&& hook) {
    return jamming_search(scene, x, minimizer, conv, jp, st, hook);
  };
  const auto ref = uninterrupted<S, jamming_state<S>>(search);
  REQUIRE(ref.second.result.status == jamming_status::converged);
  const long steps = ref.second.result.minimizations;
  REQUIRE(steps > 12);
  // in the bisection, in the final compression and in the final decompression
  for (const long stop_at : {2L, steps / 2, steps - 3}) {
    CAPTURE(stop_at);
    const auto resumed = stopped_and_resumed<S, jamming_state<S>>(search, {stop_at, 1, 2});
    check_same_packing(resumed.first, ref.first);
    CHECK(bits(resumed.second) == bits(ref.second));
    CHECK(resumed.second.result.phi_j == ref.second.result.phi_j);
  }
}

TEST_CASE_TEMPLATE("cyclic shear at constant volume and uniform shear at constant pressure resume to the same bits", S, double,
                   long double) {
  const conjugate_gradient minimizer;
  const max_force_below conv{force_tolerance<S>()};
  cyclic_parameters cp;
  cp.dgamma = 2e-3;
  cp.amplitude = 6e-3;
  cp.cycles = 3;
  cp.stop_when_absorbed = false;
  auto cyclic = [&](auto& scene, auto& x, shear_state<3, S>& st, auto&& hook) {
    return cyclic_shear(scene, x, minimizer, conv, cp, constant_volume{}, null_observer{}, st, hook);
  };
  const auto ref = uninterrupted<S, shear_state<3, S>>(cyclic);
  REQUIRE(ref.second.result.steps == 36);
  for (const long stop_at : {5L, 12L, 30L}) {  // inside cycle 1, at the start of cycle 2, inside cycle 3
    CAPTURE(stop_at);
    const auto resumed = stopped_and_resumed<S, shear_state<3, S>>(cyclic, {stop_at, 1});
    check_same_packing(resumed.first, ref.first);
    CHECK(bits(resumed.second) == bits(ref.second));
  }
  const constant_pressure<S> at_p{S(2e-3)};
  const aqs_parameters ap{2e-3, 0.02, 1e-11, true};
  auto uniform = [&](auto& scene, auto& x, shear_state<3, S>& st, auto&& hook) {
    return aqs_shear(scene, x, minimizer, conv, ap, at_p, null_observer{}, st, hook);
  };
  const auto ref_p = uninterrupted<S, shear_state<3, S>>(uniform);
  REQUIRE(ref_p.second.result.steps == 10);
  for (const long stop_at : {1L, 7L}) {
    CAPTURE(stop_at);
    const auto resumed = stopped_and_resumed<S, shear_state<3, S>>(uniform, {stop_at});
    check_same_packing(resumed.first, ref_p.first);
    CHECK(bits(resumed.second) == bits(ref_p.second));
    CHECK(resumed.second.result.last.observed.phi == ref_p.second.result.last.observed.phi);
  }
}

TEST_CASE("a mechanical annealing resumed in its compression, its cycles or its search gives the same bits") {
  using S = double;
  const conjugate_gradient minimizer;
  const max_force_below conv{1e-13};
  annealing_parameters ap;
  ap.phi = 0.64;
  ap.compress_step = 5e-3;
  ap.amplitude = 4e-3;
  ap.dgamma = 2e-3;
  ap.max_cycles = 2;
  ap.search.dphi_min = 1e-4;
  ap.search.final_cycle = false;
  auto anneal = [&](auto& scene, auto& x, annealing_state<3, S>& st, auto&& hook) {
    set_packing_fraction(scene, x, S(0.62));  // each run starts from the same phi (below ap.phi)
    return mechanical_annealing(scene, x, minimizer, conv, ap, null_observer{}, st, hook);
  };
  const auto ref = uninterrupted<S, annealing_state<3, S>>(anneal);
  const long cycle_steps = ref.second.shear.step;
  REQUIRE(ref.second.compression.steps == 4);  // 0.62 to 0.64 in steps of 5e-3
  REQUIRE(cycle_steps >= 8);
  REQUIRE(ref.second.result.jamming.minimizations > 3);
  // hooks: 3 in the compression (before its steps 2 to 4), then cycle_steps - 1 in the cycles
  for (const long stop_at : {2L, 6L, cycle_steps + 5}) {  // in the compression, the cycles, the search
    CAPTURE(stop_at);
    const auto resumed = stopped_and_resumed<S, annealing_state<3, S>>(
        [&](auto& scene, auto& x, annealing_state<3, S>& st, auto&& hook) {
          if (!st.compression.started) set_packing_fraction(scene, x, S(0.62));  // a fresh start, not a resume
          return mechanical_annealing(scene, x, minimizer, conv, ap, null_observer{}, st, hook);
        },
        {stop_at, 1});
    check_same_packing(resumed.first, ref.first);
    CHECK(bits(resumed.second) == bits(ref.second));
  }
}

TEST_CASE("the restored neighbor list is the interrupted run's, not a fresh build at the checkpoint") {
  auto p = start_packing<double>();
  const conjugate_gradient minimizer;
  (void)aqs_shear(p.scene, p.x, minimizer, max_force_below{1e-13}, aqs_parameters{1e-3, 5e-3, 1e-11, true});
  const auto before = p.scene.neighbors().last_build();
  REQUIRE(before.valid);
  checkpoint cp;
  save_scene(cp, "scene", p.scene, p.x);
  auto q = start_packing<double>();
  load_scene(checkpoint::parse(cp.text(), "t"), "scene", q.scene, q.x);
  // saved again before any evaluation (a resumed run checkpointed at once), the list is the same
  const auto pending = q.scene.neighbors().last_build();
  CHECK(pending.valid);
  CHECK((pending.x.array() == before.x.array()).all());
  const long builds = q.scene.neighbors().builds();
  (void)q.scene.energy(q.x);  // the first evaluation rebuilds the saved list, then keeps it
  CHECK(q.scene.neighbors().builds() == builds + 1);
  const auto after = q.scene.neighbors().last_build();
  CHECK((after.x.array() == before.x.array()).all());
  CHECK(after.strain == before.strain);
  CHECK(q.scene.neighbors().pair_count() == p.scene.neighbors().pair_count());
}

TEST_CASE("a checkpoint schedule is due every n calls, or after its interval of seconds") {
  checkpoint_schedule every3(0, 3);
  int due = 0;
  for (int k = 0; k < 9; ++k) due += every3.due() ? 1 : 0;
  CHECK(due == 3);
  checkpoint_schedule never(0, 0);
  CHECK(!never.due());
  checkpoint_schedule by_time(1e-9, 0);
  CHECK(by_time.due());
  CHECK_THROWS_WITH_AS(checkpoint_schedule(-1, 0), doctest::Contains("interval is -1 s"), invalid_input);
}
