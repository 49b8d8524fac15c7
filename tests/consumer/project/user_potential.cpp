// tests/consumer/project/user_potential.cpp
// A potential written in user code: V(r) = (epsilon/4) (1 - r/D)^4 for r < D. Its batched form
// evaluate_rinv puts it on the SIMD kernel (with jampack::native); forces are checked against
// central differences of the energy.
#include <jampack/jampack.hpp>
#include <cmath>
#include <iostream>

template <class Scalar = double>
struct quartic {
  using scalar_type = Scalar;
  Scalar epsilon{1};
  static constexpr const char* name() noexcept { return "quartic"; }
  // energy and -(1/r) dV/dr of one pair at distance r < D (the scene skips pairs beyond cutoff)
  jampack::pair_eval<Scalar> evaluate(Scalar r, Scalar d) const noexcept {
    const Scalar delta = Scalar(1) - r / d;
    return {epsilon / 4 * delta * delta * delta * delta, epsilon * delta * delta * delta / (d * r)};
  }
  // the same from r^2, 1/r and 1/D, for scalars and SIMD lanes alike: arithmetic only
  template <class V>
  jampack::pair_eval<V> evaluate_rinv(const V& r2, const V& rinv, const V& inv_d) const noexcept {
    const V delta = V(Scalar(1)) - r2 * rinv * inv_d;
    const V delta3 = delta * delta * delta;
    return {(epsilon / 4) * (delta3 * delta), (epsilon * inv_d) * (delta3 * rinv)};
  }
  Scalar cutoff(Scalar d) const noexcept { return d; }
};
static_assert(jampack::BatchedPairPotential<quartic<>>);

int main() {
  using namespace jampack;
  const index_type n = 300;
  auto p = random_packing<lees_edwards_box<3>>(bidisperse<>(n), n, 0.72, /*seed=*/5);
  scene s(quartic<>{}, p.sizes, p.box, verlet_list<3>(0.1));
  positions_t<3, double> f;
  s.energy_and_forces(p.x, f);
  double worst = 0, scale = 0;
  const double h = 1e-6;
  for (index_type i = 0; i < n; i += 7)
    for (int k = 0; k < 3; ++k) {
      auto y = p.x;
      y(k, i) += h;
      const double up = s.energy(y);
      y(k, i) -= 2 * h;
      const double down = s.energy(y);
      worst = std::max(worst, std::abs(-(up - down) / (2 * h) - f(k, i)));
      scale = std::max(scale, std::abs(f(k, i)));
    }
  std::cout << "kernel: " << s.kernel_name() << "\nmax |f + dU/dx| / max |f|: " << worst / scale << "\n";
  return scale > 0 && worst < 1e-6 * scale ? 0 : 1;
}
