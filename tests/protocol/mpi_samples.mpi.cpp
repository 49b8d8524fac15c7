// run_samples_mpi against run_samples, under mpirun -np 2 (CTest runs it so; built with
// JAMPACK_MPI only). Every rank runs every case; the checks of gathered outcomes are rank 0's.
// - the gathered values of a floating-point toy (a chaotic map whose bits depend on every
//   operation) and of a real relaxation (32 BD spheres seeded by k, FIRE) are bit-identical to
//   run_samples at threads 1 and 2, at 1 and 2 threads per rank, with more ranks than samples;
// - sample k ran on rank k % size (the static assignment), and its wall time travelled;
// - back-to-back calls keep their outcomes apart although rank 1 sends its part of the second
//   call while rank 0 still works on the first;
// - an error thrown by a sample on rank 1 arrives on rank 0 as that sample's error, and so does a
//   failed decode; the other samples keep their values;
// - on_done is called on rank 0 only, once per sample, with finished counts 1 .. samples;
// - samples < 1 and threads < 0 are refused on every rank, naming the value.

#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include "support/packings.hpp"

#include <jampack/io/checkpoint.hpp>
#include <jampack/protocol/mpi_samples.hpp>

#include <boost/mpi/communicator.hpp>
#include <boost/mpi/environment.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

using namespace jt;

namespace {

/// 64 doubles from 4e4 steps of a logistic map and a running sum of sines, seeded by k: every
/// rounding changes the bits, so any difference in how a sample is computed shows.
std::vector<double> chaotic(int k) {
  double x = 0.1 + 0.8 * (k + 1) / 64.0, s = 0;
  std::vector<double> out;
  for (int i = 0; i < 40000; ++i) {
    x = 3.9999 * x * (1 - x);
    s += std::sin(x * (i + 1)) / std::sqrt(double(i + 1));
    if (i % 625 == 0) out.push_back(s + x);
  }
  return out;
}

/// Exact text of a vector of doubles and back: a checkpoint (hexfloat under a checksum).
std::string encode(const std::vector<double>& v) {
  checkpoint cp;
  cp.put_value("n", long(v.size()));
  cp.put_scalars("v", v.data(), v.size());
  return cp.text();
}
std::vector<double> decode(const std::string& text) {
  const auto cp = checkpoint::parse(text, "(wire)");
  return cp.get_scalars<double>("v", std::size_t(cp.get<long>("n")));
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return !a.empty() && a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

/// On rank 0: every gathered outcome is ok and bit for bit the threaded run's; elsewhere: none.
template <class Fn>
void check_against_threads(const boost::mpi::communicator& world, int samples, int threads_per_rank, Fn fn) {
  CAPTURE(samples);
  CAPTURE(threads_per_rank);
  const auto gathered = run_samples_mpi(world, samples, threads_per_rank, fn, encode, decode);
  if (world.rank() != 0) {
    CHECK(gathered.empty());
    return;
  }
  REQUIRE(gathered.size() == std::size_t(samples));
  for (int threads : {1, 2}) {
    CAPTURE(threads);
    const auto threaded = run_samples(samples, threads, fn);
    for (int k = 0; k < samples; ++k) {
      CAPTURE(k);
      CHECK(gathered[std::size_t(k)].ok());
      CHECK(same_bits(gathered[std::size_t(k)].value, threaded[std::size_t(k)].value));
    }
  }
}

}  // namespace

TEST_CASE("the job has at least 2 ranks (run under mpirun -np 2; else the cases below test one rank only)") {
  REQUIRE(boost::mpi::communicator().size() >= 2);
}

TEST_CASE("gathered floating-point results equal run_samples' bit for bit, at 1 and 2 threads per rank") {
  const boost::mpi::communicator world;
  REQUIRE_FALSE(same_bits(chaotic(0), chaotic(1)));  // the samples differ: order matters
  for (int threads : {1, 2}) check_against_threads(world, 7, threads, chaotic);
  check_against_threads(world, 1, 1, chaotic);  // fewer samples than ranks: rank 1 runs none
}

TEST_CASE("gathered relaxations (32 BD spheres, FIRE) equal run_samples' bit for bit") {
  const boost::mpi::communicator world;
  check_against_threads(world, 4, 2, fire_relaxed_positions);
}

TEST_CASE("sample k runs on rank k % size, and its wall time comes with it") {
  const boost::mpi::communicator world;
  const int samples = 5, rank = world.rank();  // fn runs on worker threads, which call no MPI
  const auto out = run_samples_mpi(
      world, samples, 2, [&](int k) { (void)chaotic(k); return rank; },
      [](int r) { return std::to_string(r); }, [](const std::string& t) { return std::stoi(t); });
  if (world.rank() != 0) return;
  for (int k = 0; k < samples; ++k) {
    CAPTURE(k);
    CHECK(out[std::size_t(k)].value == k % world.size());
    CHECK(out[std::size_t(k)].value == sample_rank(k, world.size()));
    CHECK(out[std::size_t(k)].wall_s > 0);
  }
  CHECK(samples_on_rank(5, 0, 2) == 3);
  CHECK(samples_on_rank(5, 1, 2) == 2);
  CHECK(samples_on_rank(1, 1, 2) == 0);
}

TEST_CASE("back-to-back calls keep their outcomes apart when rank 1 begins the next before rank 0 ends this one") {
  const boost::mpi::communicator world;
  auto slow_on_rank_0 = [](int k) {  // rank 0's samples (even k) take ~20 times as long
    for (int i = 0; i < (k % 2 == 0 ? 20 : 0); ++i) (void)chaotic(k);
    return chaotic(k);
  };
  const auto first = run_samples_mpi(world, 5, 1, slow_on_rank_0, encode, decode);
  const auto second = run_samples_mpi(world, 4, 1, [](int k) { return chaotic(k + 10); }, encode, decode);
  if (world.rank() != 0) return;
  REQUIRE(first.size() == 5);
  REQUIRE(second.size() == 4);
  for (int k = 0; k < 5; ++k) CHECK(same_bits(first[std::size_t(k)].value, chaotic(k)));
  for (int k = 0; k < 4; ++k) CHECK(same_bits(second[std::size_t(k)].value, chaotic(k + 10)));
}

TEST_CASE("an error in a sample on rank 1 arrives on rank 0 as that sample's error; the others keep their values") {
  const boost::mpi::communicator world;
  const int samples = 6;  // sample 3 on rank 1, sample 4 on rank 0 (with 2 ranks)
  auto fn = [](int k) {
    if (k == 3) throw invalid_input("sample three went wrong");
    if (k == 4) throw std::runtime_error("and so did four");
    return chaotic(k);
  };
  const auto out = run_samples_mpi(world, samples, 2, fn, encode, decode);
  if (world.rank() != 0) return;
  REQUIRE(world.size() == 2);
  for (int k = 0; k < samples; ++k) {
    CAPTURE(k);
    const auto& o = out[std::size_t(k)];
    if (k == 3) {
      CHECK_FALSE(o.ok());
      CHECK(o.error == "sample three went wrong");
      CHECK(o.value.empty());
    } else if (k == 4) {
      CHECK(o.error == "and so did four");
    } else {
      CHECK(o.ok());
      CHECK(same_bits(o.value, chaotic(k)));
    }
  }
}

TEST_CASE("a value that does not decode becomes its sample's error, naming the sample and the rank") {
  const boost::mpi::communicator world;
  auto bad_encode = [](const std::vector<double>& v) { return v.front() == chaotic(1).front() ? "damaged" : encode(v); };
  const auto out = run_samples_mpi(world, 4, 1, chaotic, bad_encode, decode);
  if (world.rank() != 0) return;
  CHECK_FALSE(out[1].ok());
  CHECK(out[1].error.find("decoding the result of sample 1 from rank 1 failed") != std::string::npos);
  CHECK(out[1].error.find("not a jampack checkpoint") != std::string::npos);
  for (int k : {0, 2, 3}) CHECK(same_bits(out[std::size_t(k)].value, chaotic(k)));
}

TEST_CASE("on_done runs on rank 0 only, once per sample, with finished counts 1 .. samples") {
  const boost::mpi::communicator world;
  std::vector<int> done_k, finished;
  const auto out = run_samples_mpi(world, 9, 2, chaotic, encode, decode, [&](int k, const auto& outcome, int n) {
    CHECK(same_bits(outcome.value, chaotic(k)));
    done_k.push_back(k);
    finished.push_back(n);
  });
  if (world.rank() != 0) {
    CHECK(done_k.empty());
    return;
  }
  std::sort(done_k.begin(), done_k.end());
  CHECK(done_k == std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8});
  CHECK(finished == std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9});
}

TEST_CASE("run_samples_mpi refuses samples < 1 and threads < 0 on every rank, naming the value") {
  const boost::mpi::communicator world;
  CHECK_THROWS_WITH_AS((void)run_samples_mpi(world, 0, 1, chaotic, encode, decode), doctest::Contains("sample count is 0"),
                       invalid_input);
  CHECK_THROWS_WITH_AS((void)run_samples_mpi(world, 4, -2, chaotic, encode, decode), doctest::Contains("thread count is -2"),
                       invalid_input);
}

int main(int argc, char** argv) {
  const boost::mpi::environment env(argc, argv, boost::mpi::threading::funneled);
  doctest::Context context(argc, argv);
  const int failed = context.run();
  std::printf("rank %d of %d: doctest %s\n", boost::mpi::communicator().rank(), boost::mpi::communicator().size(),
              failed ? "FAILED" : "passed");
  return failed;
}
