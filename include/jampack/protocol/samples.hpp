#pragma once
/// \file
/// Independent samples of one protocol on threads. Sample k is computed by fn(k) alone (give
/// it the seed s + k), so its result does not depend on the thread count or on which thread
/// ran it: the results are bit-identical at any `threads`. A sample that throws records its
/// message and the others go on.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "../core/error.hpp"
#include "../core/null_observer.hpp"

namespace jampack {

/// What one sample gave: its value, or the error that stopped it.
template <class R>
struct sample_outcome {
  R value{};
  std::string error;   ///< empty when the sample ran to its end
  double wall_s = 0;   ///< wall-clock seconds the sample took
  bool ok() const noexcept { return error.empty(); }
};

/// Worker threads for `threads` (0: every core) and `samples`: never more threads than samples.
inline int sample_threads(int threads, int samples) {
  if (threads < 0) detail::throw_invalid("thread count is ", threads, "; it must be >= 0 (0: all cores)");
  if (threads == 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min(threads, samples));
}

/// Runs fn(k) for k = 0 .. samples-1 on `threads` workers (0: every core); `on_done(k, outcome,
/// finished)` is called under a lock as each sample ends (progress lines). Returns the outcomes
/// in sample order.
template <class Fn, class Done = null_observer>
[[nodiscard]] auto run_samples(int samples, int threads, Fn&& fn, Done&& on_done = {})
    -> std::vector<sample_outcome<std::invoke_result_t<Fn&, int>>> {
  using R = std::invoke_result_t<Fn&, int>;
  if (samples < 1) detail::throw_invalid("sample count is ", samples, "; it must be >= 1");
  const int workers = sample_threads(threads, samples);
  std::vector<sample_outcome<R>> out(static_cast<std::size_t>(samples));
  std::atomic<int> next{0};
  std::mutex lock;
  int finished = 0;
  auto work = [&] {
    for (int k = next++; k < samples; k = next++) {
      sample_outcome<R> r;
      const auto t0 = std::chrono::steady_clock::now();
      try {
        r.value = fn(k);
      } catch (const std::exception& e) {
        r.error = e.what();
      }
      r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::lock_guard guard(lock);
      out[static_cast<std::size_t>(k)] = std::move(r);
      ++finished;
      if constexpr (!is_null_observer_v<Done>) on_done(k, out[static_cast<std::size_t>(k)], finished);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return out;
}

}  // namespace jampack
