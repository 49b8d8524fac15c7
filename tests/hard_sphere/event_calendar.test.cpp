// Event calendars of the EDMD: on random sequences of updates shaped like an event-driven run
// (pop the earliest, give it a later time, move a few others), top() is the brute-force
// minimum over all pending times, for the binary heap and for the bucket calendar; and EDMD
// runs the same event sequence on either.
#include <doctest/doctest.h>

#include <jampack/core/random.hpp>
#include <jampack/dispersity/polydisperse.hpp>
#include <jampack/hard_sphere/bucket_calendar.hpp>
#include <jampack/hard_sphere/edmd.hpp>
#include <jampack/hard_sphere/event_calendar.hpp>
#include <jampack/hard_sphere/preparation.hpp>

#include <cmath>
#include <limits>
#include <vector>

using namespace jampack;

namespace {

const double inf = std::numeric_limits<double>::infinity();

/// The time of the calendar's top equals the smallest of `times` (ties: any particle holding it).
template <class C>
void check_top(C& cal, const std::vector<double>& times) {
  double smallest = inf;
  for (double t : times) smallest = std::min(smallest, t);
  const index_type top = cal.top();
  REQUIRE(cal.top_time() == smallest);
  REQUIRE(times[static_cast<std::size_t>(top)] == smallest);
  REQUIRE(cal.time_of(top) == smallest);
}

/// An event-driven sequence on n particles: `steps` times, pop the earliest and give it (and,
/// with probability 1/2, a random partner) a new time now + lead; now and then a particle gets
/// a time before the current top (a thermostat kick between events), +inf (a particle at rest),
/// a tie with the top, or a lead 1e6 times longer than usual (a far event).
template <class C>
void event_driven_sequence(C& cal, index_type n, int steps, std::uint64_t seed, double mean_lead) {
  rng gen(seed);
  cal.reset(n);
  std::vector<double> times(static_cast<std::size_t>(n), inf);
  check_top(cal, times);  // all at +inf
  auto set = [&](index_type i, double t) {
    cal.update(i, t);
    times[static_cast<std::size_t>(i)] = t;
  };
  for (index_type i = 0; i < n; ++i) set(i, mean_lead * -std::log(1 - gen.uniform()));
  double now = 0;
  for (int s = 0; s < steps; ++s) {
    check_top(cal, times);
    const index_type i = cal.top();
    now = cal.top_time();
    if (std::isinf(now)) now = 0;
    const double u = gen.uniform();
    double lead = mean_lead * -std::log(1 - gen.uniform());
    if (u < 0.01) lead *= 1e6;
    set(i, u > 0.01 && u < 0.02 ? inf : now + lead);
    if (gen.uniform() < 0.5) {
      const auto j = static_cast<index_type>(gen.below(static_cast<std::uint64_t>(n)));
      const double v = gen.uniform();
      if (v < 0.03) set(j, now);                         // a tie with the event just done
      else if (v < 0.06) set(j, now + 0.5 * (cal.top_time() - now));  // before the next top
      else set(j, now + mean_lead * -std::log(1 - gen.uniform()));
    }
    if (s % 211 == 0) REQUIRE(cal.valid());
  }
  CHECK(cal.valid());
}

}  // namespace

TEST_CASE_TEMPLATE("an event calendar's top is the brute-force minimum of all pending times", C, binary_heap_calendar<>,
                   bucket_calendar<>) {
  C cal;
  SUBCASE("1000 particles, leads of order 1") { event_driven_sequence(cal, 1000, 20000, 3, 1.0); }
  SUBCASE("64 particles, leads of order 1e-9 at times of order 1e3") {
    cal.reset(64);
    std::vector<double> times(64, inf);
    rng gen(9);
    for (index_type i = 0; i < 64; ++i) {
      times[static_cast<std::size_t>(i)] = 1e3 + 1e-9 * gen.uniform();
      cal.update(i, times[static_cast<std::size_t>(i)]);
    }
    for (int s = 0; s < 5000; ++s) {
      check_top(cal, times);
      const index_type i = cal.top();
      times[static_cast<std::size_t>(i)] = cal.top_time() + 1e-9 * gen.uniform();
      cal.update(i, times[static_cast<std::size_t>(i)]);
    }
    CHECK(cal.valid());
  }
  SUBCASE("2 particles, one of them always at rest") {
    cal.reset(2);
    cal.update(1, 5.0);
    CHECK(cal.top() == 1);
    cal.update(1, inf);
    CHECK(std::isinf(cal.top_time()));
    cal.update(0, 2.0);
    CHECK(cal.top() == 0);
    CHECK(cal.valid());
  }
}

TEST_CASE("the bucket calendar re-tunes its bucket width when the time scale of the events changes") {
  // leads of order 1 for a while, then every particle at leads of order 1e-6: with the old width
  // every top() would scan one bucket holding all particles, so the calendar must narrow its
  // buckets; the brute-force minimum holds throughout either way
  bucket_calendar<> cal;
  const index_type n = 500;
  cal.reset(n);
  std::vector<double> times(static_cast<std::size_t>(n));
  rng gen(5);
  auto set = [&](index_type i, double t) {
    cal.update(i, t);
    times[static_cast<std::size_t>(i)] = t;
  };
  for (index_type i = 0; i < n; ++i) set(i, gen.uniform());
  double width_before = 0;
  for (int s = 0; s < 20 * n; ++s) {
    if (s == 5 * n) {
      width_before = cal.width();
      const double now = cal.top_time();
      for (index_type i = 0; i < n; ++i) set(i, now + 1e-6 * gen.uniform());
    }
    check_top(cal, times);
    const double scale = s < 5 * n ? 1.0 : 1e-6;
    set(cal.top(), cal.top_time() + scale * gen.uniform());
  }
  CHECK(cal.valid());
  MESSAGE("bucket width " << width_before << " with leads of 1, " << cal.width() << " with leads of 1e-6");
  CHECK(cal.width() < 1e-4 * width_before);
}

TEST_CASE("EDMD on the bucket calendar replays the binary heap's run bit for bit (NVE, thermostat, growth)") {
  // both calendars pop the exact minimum, so unless two events tie exactly the trajectories
  // are the same to the last bit: positions, velocities, collision and crossing counts
  auto start = random_hard_spheres<3>(paper_polydisperse<double>(300, 4).diameters(), 0.45, 6);
  for (int mode = 0; mode < 3; ++mode) {
    edmd_parameters p;
    p.seed = 3;
    if (mode == 1) p.andersen_rate = 0.5;
    if (mode == 2) p.growth_rate = 1e-3;
    auto sys_heap = start, sys_bucket = start;
    edmd<3, double, binary_heap_calendar<>> heap(sys_heap, p);
    edmd<3, double, bucket_calendar<>> bucket(sys_bucket, p);
    edmd_stop stop;
    stop.collisions = 20000;
    const auto rh = heap.run(stop);
    const auto rb = bucket.run(stop);
    CAPTURE(mode);
    CHECK(rh.status == edmd_status::collisions_reached);
    CHECK(rb.status == rh.status);
    CHECK(rb.run.collisions == rh.run.collisions);
    CHECK(rb.run.cell_crossings == rh.run.cell_crossings);
    CHECK(rb.run.time == rh.run.time);
    CHECK(sys_bucket.positions() == sys_heap.positions());
    CHECK(sys_bucket.diameters() == sys_heap.diameters());
    CHECK(bucket.velocities() == heap.velocities());
  }
}
