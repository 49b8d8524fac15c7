// The driver's entry check: a state with a non-finite coordinate (NaN, +inf or -inf, in a
// position or in the volume coordinate of a constant-pressure state) makes FIRE, FIRE 2.0 and CG
// return minimize_status::non_finite without evaluating the objective once (evaluations() == 0,
// and so no callback of a traced objective), with NaN value and forces, never converged, and
// the state left as it was, bit for bit; in double and long double.

#include <doctest/doctest.h>

#include "support/packings.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include "support/scalars.hpp"

using namespace jt;

namespace {

template <class F>
void for_each_minimizer(F&& f) {
  f(fire());
  f(fire2());
  f(conjugate_gradient());
}

template <class S>
S bad_value(int which) {
  return which == 0 ? std::numeric_limits<S>::quiet_NaN()
                    : which == 1 ? std::numeric_limits<S>::infinity() : -std::numeric_limits<S>::infinity();
}

/// Bytes that carry the value (an x87 long double's 6 padding bytes are garbage).
template <class S>
constexpr std::size_t value_bytes_of() {
  return std::is_same_v<S, long double> && std::numeric_limits<long double>::digits == 64 ? 10 : sizeof(S);
}

template <class X>
bool same_bits(const X& a, const X& b) {
  for (Eigen::Index k = 0; k < a.size(); ++k)
    if (std::memcmp(a.data() + k, b.data() + k, value_bytes_of<typename X::Scalar>()) != 0) return false;
  return true;
}

}  // namespace

TEST_CASE_TEMPLATE("a non-finite position makes every minimizer return non_finite without evaluating", S, JT_SCALARS) {
  const auto start = random_bd_packing<S>(32, S(0.80), 3);
  for (int which = 0; which < 3; ++which) {
    for_each_minimizer([&](auto minimizer) {
      const std::string name = minimizer.name();
      CAPTURE(name);
      CAPTURE(which);
      auto p = start;
      p.x(1, 7) = bad_value<S>(which);
      const auto before = p.x;
      long calls = 0;
      auto o = traced(energy_objective(p.scene, p.x), [&](const auto&, S) { ++calls; });
      const auto r = minimizer.minimize(o, max_force_below{force_tolerance<S>()});
      CHECK(r.status == minimize_status::non_finite);
      CHECK_FALSE(r.converged());
      CHECK(o.evaluations() == 0);
      CHECK(calls == 0);
      CHECK(r.iterations == 0);
      using std::isnan;
      CHECK(isnan(r.value));
      CHECK(isnan(r.max_force));
      CHECK(same_bits(p.x, before));
    });
  }
}

TEST_CASE_TEMPLATE("a non-finite volume coordinate of a constant-pressure state gives non_finite without evaluating", S,
                   JT_SCALARS) {
  for (int which = 0; which < 3; ++which) {
    for_each_minimizer([&](auto minimizer) {
      const std::string name = minimizer.name();
      CAPTURE(name);
      CAPTURE(which);
      auto p = random_bd_packing<S>(32, S(0.80), 3);
      const auto before = p.x;
      enthalpy_objective o(p.scene, p.x, S(1e-2));
      o.state()[o.state().size() - 1] = bad_value<S>(which);  // the log-volume coordinate
      const auto r = minimizer.minimize(o, max_force_below{force_tolerance<S>()});
      CHECK(r.status == minimize_status::non_finite);
      CHECK_FALSE(r.converged());
      CHECK(o.evaluations() == 0);
      CHECK(same_bits(p.x, before));
    });
  }
}

TEST_CASE("the same packing with finite coordinates is evaluated and converges (the check is not always on)") {
  for_each_minimizer([](auto minimizer) {
    const std::string name = minimizer.name();
    CAPTURE(name);
    auto p = random_bd_packing<double>(32, 0.80, 3);
    energy_objective o(p.scene, p.x);
    const auto r = minimizer.minimize(o, max_force_below{1e-12});
    CHECK(r.converged());
    CHECK(o.evaluations() > 0);
  });
}
