#pragma once
/// \file
/// Independent samples of one protocol over the ranks of an MPI job, on threads inside each
/// rank (run_samples). Sample k runs on rank k % size (sample_rank), computed by fn(k) alone,
/// so its value is the one run_samples gives at any thread count and any number of ranks. The
/// outcomes (value or error, wall time) are gathered to rank 0 in sample order.
///
/// The value crosses ranks as text, by a user-supplied `encode(const R&) -> std::string` and
/// `decode(const std::string&) -> R`; the per-sample results are bit-identical only if
/// decode(encode(v)) is v to the bit (a jampack::checkpoint's text() and checkpoint::parse are
/// such a pair: hexfloat scalars under a checksum). Index, error and wall time travel by
/// Boost.Serialization (binary, exact).
///
/// Needs Boost.MPI and an MPI (CMake target jampack::mpi); not part of jampack.hpp. MPI must be
/// initialized with at least MPI_THREAD_FUNNELED (`boost::mpi::environment env(argc, argv,
/// boost::mpi::threading::funneled)`): each rank's samples run on worker threads while its
/// main thread alone calls MPI.

#include <boost/mpi/communicator.hpp>
#include <boost/mpi/environment.hpp>
#include <boost/serialization/string.hpp>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "samples.hpp"

namespace jampack {

/// The rank that runs sample k in a job of `ranks` ranks: k % ranks, fixed before any sample
/// runs (a static assignment: which rank computes a sample never depends on timing).
inline int sample_rank(int k, int ranks) noexcept { return k % ranks; }

/// How many of `samples` samples rank `rank` of `ranks` runs (samples rank, rank + ranks, ...).
inline int samples_on_rank(int samples, int rank, int ranks) noexcept {
  return samples > rank ? (samples - 1 - rank) / ranks + 1 : 0;
}

namespace detail {

/// One outcome on the wire, from a rank to rank 0.
struct wire_outcome {
  int k = -1;
  std::string value;  ///< encode(value) of a sample that ran to its end, else empty
  std::string error;
  double wall_s = 0;
  template <class Archive>
  void serialize(Archive& ar, unsigned /*version*/) {
    ar & k & value & error & wall_s;
  }
};

inline constexpr int sample_outcome_tag = 0x6a70;  // "jp"

/// The outcomes a rank's worker threads finished, handed to its main thread (which alone
/// calls MPI); a failure of the workers themselves travels as an exception.
template <class R>
class outcome_queue {
 public:
  void push(int k, sample_outcome<R> o) {
    {
      std::lock_guard guard(m_lock);
      m_items.emplace_back(k, std::move(o));
    }
    m_ready.notify_one();
  }
  void fail(std::exception_ptr e) {
    {
      std::lock_guard guard(m_lock);
      m_failure = std::move(e);
    }
    m_ready.notify_one();
  }
  /// The next finished outcome, waiting at most `wait` for one; rethrows a workers' failure.
  std::optional<std::pair<int, sample_outcome<R>>> pop(std::chrono::milliseconds wait) {
    std::unique_lock guard(m_lock);
    m_ready.wait_for(guard, wait, [&] { return !m_items.empty() || m_failure; });
    if (m_failure) std::rethrow_exception(m_failure);
    if (m_items.empty()) return std::nullopt;
    auto item = std::move(m_items.front());
    m_items.pop_front();
    return item;
  }

 private:
  std::mutex m_lock;
  std::condition_variable m_ready;
  std::deque<std::pair<int, sample_outcome<R>>> m_items;
  std::exception_ptr m_failure;
};

/// This rank's samples on `threads` worker threads, in a thread of their own; each outcome
/// goes to `queue` as it ends. The returned thread joins when destroyed.
template <class R, class Fn>
std::jthread start_local_samples(int rank, int ranks, int local, int threads, Fn& fn, outcome_queue<R>& queue) {
  return std::jthread([rank, ranks, local, threads, &fn, &queue] {
    try {
      (void)run_samples(
          local, threads, [&](int i) { return fn(rank + i * ranks); },
          [&](int i, const sample_outcome<R>& o, int) { queue.push(rank + i * ranks, o); });
    } catch (...) {
      queue.fail(std::current_exception());
    }
  });
}

/// A rank's outcome as it goes on the wire (an encoding failure becomes the sample's error).
template <class R, class Encode>
wire_outcome to_wire(int k, const sample_outcome<R>& o, Encode& encode) {
  wire_outcome w{k, {}, o.error, o.wall_s};
  if (o.ok()) {
    try {
      w.value = encode(o.value);
    } catch (const std::exception& e) {
      w.error = "encoding the result of sample " + std::to_string(k) + " failed: " + e.what();
    }
  }
  return w;
}

/// The outcome rank 0 rebuilds from the wire (a decoding failure becomes the sample's error).
template <class R, class Decode>
sample_outcome<R> from_wire(const wire_outcome& w, int source, Decode& decode) {
  sample_outcome<R> o;
  o.error = w.error;
  o.wall_s = w.wall_s;
  if (o.ok()) {
    try {
      o.value = decode(w.value);
    } catch (const std::exception& e) {
      o.error = "decoding the result of sample " + std::to_string(w.k) + " from rank " + std::to_string(source) + " failed: " + e.what();
    }
  }
  return o;
}

/// Rank 0: its own outcomes from `queue` and the others' from the wire, until all `samples`
/// are in; on_done as each arrives. A rank is probed only while it owes outcomes of this call:
/// what it sends after them (its part of a next call, which it may begin before rank 0 ends
/// this one) stays queued for that call, since MPI keeps one sender's messages in order.
template <class R, class Decode, class Done>
std::vector<sample_outcome<R>> gather_outcomes(const boost::mpi::communicator& comm, int samples, outcome_queue<R>& queue,
                                               Decode& decode, Done& on_done) {
  std::vector<sample_outcome<R>> out(static_cast<std::size_t>(samples));
  std::vector<bool> seen(static_cast<std::size_t>(samples), false);
  std::vector<int> owed(static_cast<std::size_t>(comm.size()));
  for (int r = 1; r < comm.size(); ++r) owed[std::size_t(r)] = samples_on_rank(samples, r, comm.size());
  int finished = 0;
  auto store = [&](int k, sample_outcome<R> o) {
    out[std::size_t(k)] = std::move(o);
    ++finished;
    if constexpr (!is_null_observer_v<Done>) on_done(k, out[std::size_t(k)], finished);
  };
  while (finished < samples) {
    bool idle = true;
    for (int r = 1; r < comm.size(); ++r)
      while (owed[std::size_t(r)] > 0 && comm.iprobe(r, sample_outcome_tag)) {
        wire_outcome w;
        comm.recv(r, sample_outcome_tag, w);
        if (w.k < 0 || w.k >= samples || sample_rank(w.k, comm.size()) != r || seen[std::size_t(w.k)])
          throw_invalid("rank ", r, " sent an outcome for sample ", w.k, ", which is not one rank 0 waits for from it (",
                        samples, " samples over ", comm.size(), " ranks)");
        seen[std::size_t(w.k)] = true;
        --owed[std::size_t(r)];
        store(w.k, from_wire<R>(w, r, decode));
        idle = false;
      }
    while (auto item = queue.pop(std::chrono::milliseconds(idle ? 5 : 0))) {
      store(item->first, std::move(item->second));
      idle = false;
    }
  }
  return out;
}

}  // namespace detail

/// Runs fn(k) for k = 0 .. samples-1 over the ranks of `comm`: sample k on rank
/// sample_rank(k, size) = k % size, each rank's samples on `threads` worker threads (0: every
/// core of its node; run_samples). Every rank calls it with the same samples and fn.
///
/// Rank 0 returns the outcomes in sample order (value, error, wall time), each value exactly
/// what run_samples(samples, threads, fn) gives, provided decode(encode(v)) == v to the bit;
/// the other ranks return an empty vector. A sample that throws on any rank arrives as that
/// sample's error; so does a failed encode or decode. `on_done(k, outcome, finished)` is called
/// on rank 0 only, as rank 0 learns of each outcome (its own as they end, the others' as they
/// arrive), with finished = 1 .. samples.
///
/// invalid_input for samples < 1, threads < 0, or MPI initialized below MPI_THREAD_FUNNELED.
template <class Fn, class Encode, class Decode, class Done = null_observer>
[[nodiscard]] auto run_samples_mpi(const boost::mpi::communicator& comm, int samples, int threads, Fn&& fn, Encode&& encode,
                                   Decode&& decode, Done&& on_done = {})
    -> std::vector<sample_outcome<std::invoke_result_t<Fn&, int>>> {
  using R = std::invoke_result_t<Fn&, int>;
  if (samples < 1) detail::throw_invalid("sample count is ", samples, "; it must be >= 1");
  (void)sample_threads(threads, samples);  // refuses threads < 0 on every rank alike
  if (boost::mpi::environment::thread_level() < boost::mpi::threading::funneled)
    detail::throw_invalid("MPI runs at thread level '", boost::mpi::environment::thread_level(),
                          "'; run_samples_mpi needs 'funneled' or above (boost::mpi::environment env(argc, argv, "
                          "boost::mpi::threading::funneled))");
  const int rank = comm.rank(), ranks = comm.size();
  const int local = samples_on_rank(samples, rank, ranks);
  detail::outcome_queue<R> queue;
  std::jthread workers;
  if (local > 0) workers = detail::start_local_samples<R>(rank, ranks, local, threads, fn, queue);
  if (rank == 0) return detail::gather_outcomes<R>(comm, samples, queue, decode, on_done);
  for (int sent = 0; sent < local;)
    if (auto item = queue.pop(std::chrono::milliseconds(50))) {
      comm.send(0, detail::sample_outcome_tag, detail::to_wire(item->first, item->second, encode));
      ++sent;
    }
  return {};
}

}  // namespace jampack
