#pragma once
/// \file
/// Threads inside one evaluation (issue 17 item 4): the packed kernel over a list of full rows
/// (packed_pairs::full, every pair in the rows of both its particles), its slices cut into
/// chunks of a fixed size that the threads share out in contiguous runs.
///
/// Why the results do not depend on the thread count, to the bit:
///   - forces: a kernel on full rows writes only the forces of its own rows, each row is one
///     particle, and a row's partners are summed in the row's own order, so every force is the
///     same sum in the same order whichever thread computes it;
///   - energy, virial, contacts: each chunk sums its pairs alone, and the chunks' sums are
///     added in chunk order, with a compensated sum, after all threads are done; the chunks are
///     fixed by the list, not by the threads.
/// The last slice may hold empty rows, whose zero forces land on particles of other slices
/// (packed_pairs::write_tags); it runs last, on the caller's thread.
///
/// Every pair is met twice (once from each row), so the arithmetic is about twice that of the
/// half list, but there are no partner updates, the half list's most expensive part
/// (docs/performance.md). The results agree with the half-list kernel to round-off, not to the
/// bit (other summation orders).

#include <algorithm>
#include <thread>
#include <vector>

#include "../../core/assert.hpp"
#include "../../core/compensated_sum.hpp"
#include "../../core/config.hpp"
#include "packed_kernel.hpp"

namespace jampack::detail {

/// Slices per chunk of the threaded pass: small enough that two threads balance at N = 10^4
/// (10^4 / (8 x 128) = 10 chunks), large enough that the per-chunk sums cost nothing.
inline constexpr index_type threaded_chunk_slices = 128;

/// The pass of `packed_slices<What, L, Dim, Ghosts, true>` over all slices of `pk` (full rows)
/// on `threads` threads (the caller's one among them), totals counting each pair once.
template <unsigned What, class L, int Dim, bool Ghosts, class Potential, class Box, class Sizes>
packed_totals threaded_pass(const packed_pairs<Dim>& pk, const Potential& potential, const Box& box, const Sizes& sizes,
                            double* forces, int threads) {
  JAMPACK_ASSERT(pk.full());
  const index_type n = pk.slices();
  const index_type body = n > 0 ? n - 1 : 0;  // all but the last slice
  const index_type chunks = (body + threaded_chunk_slices - 1) / threaded_chunk_slices;
  std::vector<packed_totals> part(static_cast<std::size_t>(chunks) + 1);
  auto run = [&](index_type c0, index_type c1) {
    for (index_type c = c0; c < c1; ++c)
      part[static_cast<std::size_t>(c)] = packed_slices<What, L, Dim, Ghosts, true>(
          pk, potential, box, sizes, forces, c * threaded_chunk_slices, std::min(body, (c + 1) * threaded_chunk_slices));
  };
  const auto t = static_cast<index_type>(std::clamp<index_type>(threads, 1, std::max<index_type>(chunks, 1)));
  {
    std::vector<std::jthread> pool;
    pool.reserve(static_cast<std::size_t>(t - 1));
    for (index_type k = 1; k < t; ++k) pool.emplace_back(run, chunks * k / t, chunks * (k + 1) / t);
    run(0, chunks / t);
  }  // joined
  if (n > 0) part.back() = packed_slices<What, L, Dim, Ghosts, true>(pk, potential, box, sizes, forces, body, n);
  neumaier_sum<double> sums[7];
  index_type contacts = 0;
  for (const packed_totals& p : part) {
    for (int k = 0; k < 7; ++k) sums[k].add(p.sums[k]);
    contacts += p.contacts;
  }
  packed_totals out;
  for (int k = 0; k < 7; ++k) out.sums[k] = 0.5 * sums[k].value();  // each pair from both rows
  out.contacts = contacts / 2;
  return out;
}

}  // namespace jampack::detail
