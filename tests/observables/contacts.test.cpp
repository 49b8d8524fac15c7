// Contacts, rattlers, Z and Z_NR on small configurations with known answers. A contact is a pair
// with r < D_ij; a rattler has fewer than d + 1 contacts, and removing one lowers its partners'
// counts, so the removal repeats until every remaining particle has at least d + 1 contacts
// among the remaining ones. Z = 2 N_c / N and Z_NR = 2 (contacts among non-rattlers) / N_NR.
// The graph tests call contact_numbers(n, dim, pairs) directly; the geometric ones build disks
// and spheres whose contacts are known by construction (straddling a periodic corner) and go
// through a scene, in double and long double.

#include <doctest/doctest.h>

#include "support/cases.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <set>
#include <utility>
#include <vector>
#include "support/scalars.hpp"

using namespace jt;

namespace {

using pair_list = std::vector<std::pair<index_type, index_type>>;

/// All pairs of the particles in `members` (a complete graph: everyone touches everyone).
void add_clique(pair_list& p, const std::vector<index_type>& members) {
  for (std::size_t a = 0; a < members.size(); ++a)
    for (std::size_t b = a + 1; b < members.size(); ++b) p.emplace_back(members[a], members[b]);
}

std::vector<index_type> rattlers_of(const contact_statistics& s) {
  std::vector<index_type> r;
  for (std::size_t i = 0; i < s.is_rattler.size(); ++i)
    if (s.is_rattler[i]) r.push_back(static_cast<index_type>(i));
  return r;
}

void check_statistics(const contact_statistics& s, index_type n, index_type contacts, std::vector<index_type> rattlers,
                      index_type non_rattler_contacts) {
  CHECK(s.particles == n);
  CHECK(s.contacts == contacts);
  CHECK(rattlers_of(s) == rattlers);
  CHECK(s.rattlers == static_cast<index_type>(rattlers.size()));
  CHECK(s.non_rattlers == n - static_cast<index_type>(rattlers.size()));
  CHECK(s.non_rattler_contacts == non_rattler_contacts);
  CHECK(s.z == doctest::Approx(2.0 * contacts / n));
  const index_type nr = n - static_cast<index_type>(rattlers.size());
  CHECK(s.z_nr == doctest::Approx(nr > 0 ? 2.0 * non_rattler_contacts / nr : 0.0));
}

}  // namespace

TEST_CASE("a particle with d contacts is a rattler, one with d + 1 is not") {
  SUBCASE("2D: d + 1 = 3") {
    pair_list p;
    add_clique(p, {0, 1, 2, 3});  // each of 0..3 has 3 contacts
    p.insert(p.end(), {{4, 0}, {4, 1}});          // 4: two contacts (= d)
    p.insert(p.end(), {{5, 0}, {5, 1}, {5, 2}});  // 5: three contacts (= d + 1)
    const auto s = contact_numbers(6, 2, p);
    check_statistics(s, 6, 11, {4}, 9);
    CHECK(s.z_nr == doctest::Approx(18.0 / 5));
  }
  SUBCASE("3D: d + 1 = 4") {
    pair_list p;
    add_clique(p, {0, 1, 2, 3, 4});  // each has 4 contacts
    p.insert(p.end(), {{5, 0}, {5, 1}, {5, 2}});          // 5: three (= d)
    p.insert(p.end(), {{6, 0}, {6, 1}, {6, 2}, {6, 3}});  // 6: four (= d + 1)
    const auto s = contact_numbers(7, 3, p);
    check_statistics(s, 7, 17, {5}, 14);
    CHECK(s.z == doctest::Approx(34.0 / 7));
    CHECK(s.z_nr == doctest::Approx(28.0 / 6));
  }
  SUBCASE("the same pairs are judged against d + 1 of the dimension asked for") {
    pair_list p;
    add_clique(p, {0, 1, 2, 3});  // 3 contacts each: rigid in 2D, rattlers in 3D
    check_statistics(contact_numbers(4, 2, p), 4, 6, {}, 6);
    check_statistics(contact_numbers(4, 3, p), 4, 6, {0, 1, 2, 3}, 0);
  }
}

TEST_CASE("rattlers are removed recursively: a removal can make a neighbor a rattler") {
  SUBCASE("2D: one step of recursion") {
    pair_list p;
    add_clique(p, {0, 1, 2, 3});
    p.insert(p.end(), {{4, 0}, {4, 1}, {4, 5}});  // 4: three contacts, one of them with a rattler
    p.insert(p.end(), {{5, 2}});                  // 5: two contacts (4 and 2)
    const auto s = contact_numbers(6, 2, p);
    check_statistics(s, 6, 10, {4, 5}, 6);
    CHECK(s.z_nr == doctest::Approx(3.0));
  }
  SUBCASE("3D: one step of recursion") {
    pair_list p;
    add_clique(p, {0, 1, 2, 3, 4});
    p.insert(p.end(), {{5, 0}, {5, 1}, {5, 2}, {5, 6}});  // 5: four contacts, one with a rattler
    p.insert(p.end(), {{6, 3}, {6, 4}});                  // 6: three contacts (5, 3, 4)
    check_statistics(contact_numbers(7, 3, p), 7, 16, {5, 6}, 10);
  }
  SUBCASE("a strip of triangles unravels from its end") {
    // i touches i+1 and i+2: the ends have 2 and 3 contacts, the rest 4; removing particle 0
    // takes 1 below 3, then 2, then 3, ... down the whole strip
    pair_list p;
    const index_type n = 12;
    for (index_type i = 0; i + 1 < n; ++i) p.emplace_back(i, i + 1);
    for (index_type i = 0; i + 2 < n; ++i) p.emplace_back(i, i + 2);
    std::vector<index_type> all(n);
    std::iota(all.begin(), all.end(), 0);
    check_statistics(contact_numbers(n, 2, p), n, static_cast<index_type>(p.size()), all, 0);
    // closed into a ring every particle keeps 4 contacts: nothing unravels
    p.emplace_back(n - 2, 0);
    p.emplace_back(n - 1, 0);
    p.emplace_back(n - 1, 1);
    check_statistics(contact_numbers(n, 2, p), n, static_cast<index_type>(p.size()), {}, static_cast<index_type>(p.size()));
  }
  SUBCASE("the result depends neither on the order of the pairs nor on the labels") {
    pair_list p;
    add_clique(p, {0, 1, 2, 3});
    p.insert(p.end(), {{4, 0}, {4, 1}, {4, 5}, {5, 2}, {6, 7}, {8, 3}});
    const auto ref = contact_numbers(9, 2, p);
    std::vector<index_type> relabel = {7, 3, 8, 0, 5, 1, 6, 2, 4};  // old i -> new relabel[i]
    rng gen(2);
    for (int trial = 0; trial < 5; ++trial) {
      pair_list q;
      for (auto [i, j] : p) {
        if (gen.below(2)) std::swap(i, j);
        q.emplace_back(relabel[static_cast<std::size_t>(i)], relabel[static_cast<std::size_t>(j)]);
      }
      for (std::size_t k = q.size(); k > 1; --k) std::swap(q[k - 1], q[gen.below(k)]);
      const auto s = contact_numbers(9, 2, q);
      CHECK(s.rattlers == ref.rattlers);
      CHECK(s.non_rattler_contacts == ref.non_rattler_contacts);
      for (index_type i = 0; i < 9; ++i)
        CHECK(s.is_rattler[static_cast<std::size_t>(relabel[static_cast<std::size_t>(i)])] ==
              ref.is_rattler[static_cast<std::size_t>(i)]);
    }
  }
  SUBCASE("no contacts: everyone is a rattler and Z_NR is 0") {
    check_statistics(contact_numbers(5, 3, {}), 5, 0, {0, 1, 2, 3, 4}, 0);
  }
}

namespace {

/// The contact pairs of a scene, as a sorted set of (i < j).
template <class Scene, class X>
std::set<std::pair<index_type, index_type>> contact_set(Scene& s, const X& x) {
  std::set<std::pair<index_type, index_type>> out;
  for (auto [i, j] : contact_pairs(s, x)) out.emplace(std::min(i, j), std::max(i, j));
  return out;
}

}  // namespace

// Equal disks (D = 1) with contact distance a = 0.98 around the corner of a periodic box: a
// centre disk 0 and a hexagonal ring 1..6 (every ring disk touches the centre and its two ring
// neighbours: 3 contacts, rigid in 2D); disk 7 touches ring disks 1 and 2 and disk 8, which
// touches nothing else (8 is a rattler, then 7 is); disk 9 is alone; disks 10 and 11 touch each
// other only, across the x boundary.
TEST_CASE_TEMPLATE("contacts, rattlers and Z_NR of a hand-built 2D cluster, through a scene", S, JT_SCALARS) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S a = S(0.98);
  const S pi = jampack::pi<S>();
  positions_t<2, S> x(2, 12);
  x.col(0) = vector_t<2, S>(0, 0);
  for (int k = 0; k < 6; ++k) x.col(1 + k) = a * vector_t<2, S>(cos(k * pi / 3), sin(k * pi / 3));
  x.col(7) = x.col(1) + x.col(2);                                      // equilateral with 1 and 2
  x.col(8) = x.col(7) + a * vector_t<2, S>(sqrt(S(3)) / 2, S(1) / 2);  // outward along 30 degrees
  x.col(9) = vector_t<2, S>(6, 6);
  x.col(10) = vector_t<2, S>(S(11.7), 6);
  x.col(11) = vector_t<2, S>(S(11.7) + a - 12, 6);  // 0.98 away through the boundary at x = 12
  const std::set<std::pair<index_type, index_type>> expected = {
      {0, 1}, {0, 2}, {0, 3}, {0, 4}, {0, 5}, {0, 6}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {5, 6}, {1, 6},
      {1, 7}, {2, 7}, {7, 8}, {10, 11}};
  const auto check_scene = [&](auto& s) {
    CHECK(contact_set(s, x) == expected);
    const auto st = contact_numbers(s, x);
    check_statistics(st, 12, 16, {7, 8, 9, 10, 11}, 12);
    CHECK(st.z_nr == doctest::Approx(24.0 / 7));
    positions_t<2, S> f;
    CHECK(s.evaluate(x, f).contacts == 16);
  };
  scene pb(harmonic<S>{}, monodisperse<S>{}, periodic_box<2, S>(vector_t<2, S>(12, 12)), all_pairs{});
  check_scene(pb);
  scene le(hertzian<S>{}, monodisperse<S>{}, lees_edwards_box<2, S>(vector_t<2, S>(12, 12), S(0.37)),
           verlet_list<2, S>(S(0.2)));
  check_scene(le);
}

// Equal spheres with contact distance a = 0.98 at the corner of a periodic box: a centre sphere
// and the 12 vertices of a cuboctahedron of edge a (each vertex touches the centre and 4
// vertices: 5 contacts); sphere 13 sits on a square face and touches its 4 vertices (d + 1 = 4:
// not a rattler); sphere 14 sits on a triangular face and touches its 3 vertices (d: a rattler).
TEST_CASE_TEMPLATE("contacts, rattlers and Z_NR of a hand-built 3D cluster, through a scene", S, JT_SCALARS) {
  using std::sqrt;
  const S a = S(0.98);
  const S c = a / sqrt(S(2));
  positions_t<3, S> x(3, 15);
  x.col(0) = vector_t<3, S>::Zero();
  int v = 1;
  for (int s1 : {-1, 1})
    for (int s2 : {-1, 1}) {
      x.col(v++) = c * vector_t<3, S>(S(s1), S(s2), 0);
      x.col(v++) = c * vector_t<3, S>(S(s1), 0, S(s2));
      x.col(v++) = c * vector_t<3, S>(0, S(s1), S(s2));
    }
  REQUIRE(v == 13);
  x.col(13) = vector_t<3, S>(2 * c, 0, 0);  // above the square face x = c: distance a to its 4 vertices
  // above the triangular face (-c,-c,0), (-c,0,-c), (0,-c,-c): centroid -(2c/3)(1,1,1), height a sqrt(2/3)
  x.col(14) = -(2 * c / 3 + a * sqrt(S(2) / S(3)) / sqrt(S(3))) * vector_t<3, S>::Ones();
  // expected contacts by construction: centre-vertex, vertex-vertex at distance a, and the caps
  std::set<std::pair<index_type, index_type>> expected;
  for (index_type i = 1; i <= 12; ++i) expected.emplace(0, i);
  int edges = 0;
  for (index_type i = 1; i <= 12; ++i)
    for (index_type j = i + 1; j <= 12; ++j)
      if ((x.col(i) - x.col(j)).norm() < a * (1 + S(1e-9))) {
        expected.emplace(i, j);
        ++edges;
      }
  REQUIRE(edges == 24);  // the cuboctahedron has 24 edges
  int square = 0, triangle = 0;
  for (index_type i = 1; i <= 12; ++i) {
    if (x(0, i) > S(0.5)) {
      expected.emplace(i, 13);
      ++square;
    }
    if (x(0, i) <= 0 && x(1, i) <= 0 && x(2, i) <= 0) {
      expected.emplace(i, 14);
      ++triangle;
    }
  }
  REQUIRE(square == 4);
  REQUIRE(triangle == 3);
  const auto check_scene = [&](auto& s) {
    CHECK(contact_set(s, x) == expected);
    const auto st = contact_numbers(s, x);
    check_statistics(st, 15, 43, {14}, 40);
    CHECK(st.z == doctest::Approx(86.0 / 15));
    CHECK(st.z_nr == doctest::Approx(80.0 / 14));
  };
  scene pb(harmonic<S>{}, monodisperse<S>{}, periodic_box<3, S>::cube(S(1000)), all_pairs{});
  check_scene(pb);
  scene le(harmonic<S>{}, monodisperse<S>{}, lees_edwards_box<3, S>::cube(S(1000), S(-0.41)), cell_list<3>{});
  check_scene(le);
}
