// run_samples against running the samples one after the other:
// - the outcomes come back in sample order, each the value fn(k) gives when called alone, bit
//   for bit, at threads 1, 2, 4 and 0 (every core) and with more threads than samples: for a
//   hash loop and for a real relaxation (32 BD spheres seeded by k, FIRE);
// - a sample that throws records its message and only it; the others finish with their values;
// - on_done is called once per sample, with finished counts 1 .. samples;
// - samples < 1 and threads < 0 are refused with invalid_input naming the value.

#include <doctest/doctest.h>

#include "support/packings.hpp"

#include <jampack/protocol/samples.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

using namespace jt;

namespace {

/// A deterministic, thread-independent value of k: 2e5 rounds of SplitMix64-like mixing.
std::uint64_t hash_loop(int k) {
  std::uint64_t z = std::uint64_t(k) * 0x9e3779b97f4a7c15ULL + 1;
  for (int i = 0; i < 200000; ++i) {
    z ^= z >> 30;
    z *= 0xbf58476d1ce4e5b9ULL;
    z ^= z >> 27;
  }
  return z;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

}  // namespace

TEST_CASE("run_samples returns fn(k) in sample order, the same at 1, 2, 4 and all threads (hash loop)") {
  const int samples = 13;
  std::vector<std::uint64_t> alone;
  for (int k = 0; k < samples; ++k) alone.push_back(hash_loop(k));
  for (int threads : {1, 2, 4, 0, 50}) {
    CAPTURE(threads);
    const auto out = run_samples(samples, threads, hash_loop);
    REQUIRE(out.size() == std::size_t(samples));
    bool same = true, ok = true;
    for (int k = 0; k < samples; ++k) {
      same = same && out[std::size_t(k)].value == alone[std::size_t(k)];
      ok = ok && out[std::size_t(k)].ok() && out[std::size_t(k)].wall_s >= 0;
    }
    CHECK(same);
    CHECK(ok);
  }
}

TEST_CASE("run_samples of a relaxation seeded by k is bit-identical at threads 1, 2 and 4 and to fn(k) alone") {
  const int samples = 6;
  std::vector<std::vector<double>> alone;
  for (int k = 0; k < samples; ++k) alone.push_back(fire_relaxed_positions(k));
  REQUIRE_FALSE(same_bits(alone[0], alone[1]));  // the samples differ: order matters
  for (int threads : {1, 2, 4}) {
    CAPTURE(threads);
    const auto out = run_samples(samples, threads, fire_relaxed_positions);
    for (int k = 0; k < samples; ++k) {
      CAPTURE(k);
      CHECK(out[std::size_t(k)].ok());
      CHECK(same_bits(out[std::size_t(k)].value, alone[std::size_t(k)]));
    }
  }
}

TEST_CASE("a sample that throws records its message; the others finish with their values") {
  for (int threads : {1, 3}) {
    CAPTURE(threads);
    const auto out = run_samples(7, threads, [](int k) -> std::uint64_t {
      if (k == 4) throw invalid_input("sample four went wrong");
      if (k == 5) throw std::runtime_error("and so did five");
      return hash_loop(k);
    });
    REQUIRE(out.size() == 7);
    for (int k = 0; k < 7; ++k) {
      CAPTURE(k);
      const auto& o = out[std::size_t(k)];
      if (k == 4) {
        CHECK_FALSE(o.ok());
        CHECK(o.error == "sample four went wrong");
      } else if (k == 5) {
        CHECK_FALSE(o.ok());
        CHECK(o.error == "and so did five");
      } else {
        CHECK(o.ok());
        CHECK(o.value == hash_loop(k));
      }
    }
  }
}

TEST_CASE("on_done is called once per sample with finished counts 1 .. samples") {
  std::vector<int> done_k, finished;
  const auto out = run_samples(9, 3, hash_loop, [&](int k, const auto& outcome, int n) {
    CHECK(outcome.value == hash_loop(k));  // the outcome is stored before the call
    done_k.push_back(k);
    finished.push_back(n);
  });
  std::sort(done_k.begin(), done_k.end());
  CHECK(done_k == std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8});
  CHECK(finished == std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9});  // under the lock: in order
}

TEST_CASE("run_samples refuses samples < 1 and threads < 0, naming the value") {
  CHECK_THROWS_WITH_AS((void)run_samples(0, 1, hash_loop), doctest::Contains("sample count is 0"), invalid_input);
  CHECK_THROWS_WITH_AS((void)run_samples(-3, 1, hash_loop), doctest::Contains("sample count is -3"), invalid_input);
  CHECK_THROWS_WITH_AS((void)run_samples(4, -1, hash_loop), doctest::Contains("thread count is -1"), invalid_input);
  CHECK(sample_threads(0, 1) == 1);
  CHECK(sample_threads(8, 3) == 3);
  CHECK(sample_threads(2, 10) == 2);
}
