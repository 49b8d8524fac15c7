// Multi-frame extended XYZ trajectories (io/trajectory.hpp) against independent routes:
// - the first frame reads back through the single-frame reader (read_extended_xyz) as the
//   configuration itself: positions, radii and the sheared cell, bit for bit;
// - the force column is the scene's own force on each particle (energy_and_forces), and the
//   forces sum to zero (Newton's third law, to rounding);
// - the contact column sums to twice the overlapping pairs, the rattler column flags exactly
//   contact_numbers' rattlers;
// - only every k-th step is kept; nothing is on disk before commit(), and a bad interval is
//   refused naming the value.

#include <doctest/doctest.h>

#include "support/packings.hpp"
#include "support/records.hpp"

#include <jampack/io/trajectory.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace jt;

namespace {

/// The particle lines of frame `frame` (0-based) of a trajectory file, split into fields.
std::vector<std::vector<std::string>> frame_lines(const std::string& path, int frame) {
  std::ifstream in(path);
  std::string line;
  for (int f = 0;; ++f) {
    REQUIRE(std::getline(in, line));
    const long n = std::stol(line);
    REQUIRE(std::getline(in, line));  // comment
    std::vector<std::vector<std::string>> out;
    for (long i = 0; i < n; ++i) {
      REQUIRE(std::getline(in, line));
      std::istringstream fields(line);
      std::vector<std::string> v;
      for (std::string w; fields >> w;) v.push_back(w);
      out.push_back(v);
    }
    if (f == frame) return out;
  }
}

}  // namespace

TEST_CASE("trajectory: frame 0 is the configuration; forces are the scene's, contacts and rattlers those of contact_numbers") {
  auto p = relaxed_packing<double>(64, 3);
  p.scene.box().set_strain(0.01);  // a sheared cell: the tilt must travel in the Lattice
  scratch_dir dir;
  const std::string path = dir.file("t.xyz");
  trajectory_writer traj(path, 1);
  traj.offer(p.scene, p.x, 0);
  CHECK_FALSE(std::filesystem::exists(path));
  traj.commit();
  REQUIRE(std::filesystem::exists(path));

  auto wrapped = p.x;
  wrap_into_box(p.scene.box(), wrapped);
  check_same_record(make_record(p.scene.box(), p.scene.dispersity(), wrapped), read_extended_xyz<double>(path));

  positions_t<3, double> f;
  (void)p.scene.energy_and_forces(p.x, f);
  const auto pairs = contact_pairs(p.scene, p.x);
  const auto stats = contact_numbers(p.scene, p.x);
  const auto lines = frame_lines(path, 0);
  REQUIRE(lines.size() == 64);
  long contact_sum = 0, rattlers = 0;
  double fsum[3] = {0, 0, 0};
  for (std::size_t i = 0; i < 64; ++i) {
    REQUIRE(lines[i].size() == 10);  // species, 3 pos, radius, 3 force, contacts, rattler
    for (int k = 0; k < 3; ++k) {
      const double fk = std::stod(lines[i][5 + std::size_t(k)]);
      CHECK(fk == f(k, index_type(i)));
      fsum[k] += fk;
    }
    contact_sum += std::stol(lines[i][8]);
    const bool rattler = lines[i][9] == "1";
    CHECK(rattler == bool(stats.is_rattler[i]));
    rattlers += rattler;
  }
  CHECK(contact_sum == 2 * long(pairs.size()));
  CHECK(rattlers == long(stats.rattlers));
  for (double s : fsum) CHECK(std::abs(s) < 1e-13);
}

TEST_CASE("trajectory: every k-th step is a frame; the interval must be >= 1") {
  auto p = relaxed_packing<double>(32, 5);
  scratch_dir dir;
  trajectory_writer traj(dir.file("t.xyz"), 3);
  for (long step = 0; step < 10; ++step) traj.offer(p.scene, p.x, step);  // 0, 3, 6, 9
  CHECK(traj.frames() == 4);
  traj.commit();
  std::ifstream in(dir.file("t.xyz"));
  long lines = 0, headers = 0;
  for (std::string l; std::getline(in, l); ++lines) headers += l.find("step=") != std::string::npos;
  CHECK(lines == 4 * (32 + 2));
  CHECK(headers == 4);
  CHECK_THROWS_WITH_AS(trajectory_writer(dir.file("u.xyz"), 0), doctest::Contains("frame interval is 0"), std::invalid_argument);
}
