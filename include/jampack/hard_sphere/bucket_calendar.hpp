#pragma once
/// \file
/// A bucketed event calendar (a calendar queue in the spirit of Paul, J. Comput. Phys. 221, 615
/// (2007)): O(1) per update and per top() on average, where the binary heap pays O(log N) cache
/// misses per update at large N.
///
/// Time is cut into buckets of width w; absolute bucket b(t) = floor((t - t0) / w) lives in slot
/// b mod n_slots (n_slots a power of two >= 2 N), a doubly linked list threaded through per-particle
/// arrays, so removing or inserting a particle is O(1) and nothing is allocated per event. The
/// slots cover one "year" of n_slots w; a later event shares its slot with earlier ones and is
/// skipped (its stored absolute bucket differs) until its year comes. top() scans the current
/// bucket for its earliest member and, if it is empty, walks to the next bucket: every member of
/// an earlier bucket is earlier than every member of a later one, so the minimum is exact, the
/// order of events the same as the heap's (ties aside). Events at +inf (a particle at rest) and
/// events beyond 2^60 buckets sit in a separate list looked at only when nothing else is left.
///
/// w is tuned from the pending times themselves: at the first top() after reset, and again when
/// the measured cost of top() (slots walked and members examined per call, over the last N calls)
/// exceeds a few, w = (mean lead of the pending events over the earliest) / N, about one member
/// per bucket at the front of the queue.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "../core/config.hpp"
#include "event_calendar.hpp"

namespace jampack {

/// One pending time per particle in buckets of adaptive width (see the file comment).
template <class Time = double>
class bucket_calendar {
 public:
  using time_type = Time;

  void reset(index_type n) {
    m_node.assign(static_cast<std::size_t>(n), node{});
    m_slots = std::bit_ceil(std::max<std::size_t>(2 * static_cast<std::size_t>(n), 16));
    m_head.assign(m_slots + 1, -1);  // the last head is the far list
    m_in_slots = 0;
    for (index_type i = n - 1; i >= 0; --i) link(i);
    m_width = Time(1);
    m_origin = Time(0);
    m_cur = 0;
    m_tuned = false;
    m_top_valid = false;
    m_calls = 0;
    m_work = 0;
  }
  index_type size() const noexcept { return static_cast<index_type>(m_node.size()); }
  Time time_of(index_type i) const noexcept { return m_node[static_cast<std::size_t>(i)].time; }
  /// The bucket width w now (1 until the first top()).
  Time width() const noexcept { return m_width; }

  /// Replace particle i's pending time by t.
  void update(index_type i, Time t) noexcept {
    auto& q = m_node[static_cast<std::size_t>(i)];
    const Time old = q.time;
    unlink(i);
    q.time = t;
    place(i);
    if (m_top_valid) {
      if (i == m_top) {
        m_top_valid = !(t > old);  // an earlier time keeps it on top
        m_top_time = t;
      } else if (t < m_top_time) { m_top = i; m_top_time = t; }
    }
  }

  /// The particle with the earliest time (any one of them on a tie).
  index_type top() noexcept {
    if (!m_top_valid) find_top();
    return m_top;
  }
  Time top_time() noexcept {
    if (!m_top_valid) find_top();
    return m_top_time;
  }

  /// Every particle sits in the list its time names, the lists are consistent, and the cached
  /// top (if any) is a minimum (a check for the tests).
  bool valid() const noexcept {
    std::size_t listed = 0, in_slots = 0;
    for (std::size_t s = 0; s <= m_slots; ++s) {
      index_type prev = -1;
      for (index_type i = m_head[s]; i >= 0; i = m_node[static_cast<std::size_t>(i)].next) {
        const auto& q = m_node[static_cast<std::size_t>(i)];
        if (q.prev != prev || list_of(q) != s) return false;
        if (q.bucket != far && q.bucket < m_cur) return false;  // nothing before the current bucket
        if (s < m_slots) ++in_slots;
        prev = i;
        if (++listed > m_node.size()) return false;  // a cycle
      }
    }
    if (listed != m_node.size() || in_slots != m_in_slots) return false;
    if (m_top_valid)
      for (const auto& q : m_node)
        if (q.time < m_top_time) return false;
    return true;
  }

 private:
  static constexpr Time inf() noexcept { return std::numeric_limits<Time>::infinity(); }
  static constexpr std::int64_t far = std::numeric_limits<std::int64_t>::max();  ///< bucket of the far list
  static constexpr double far_buckets = 1152921504606846976.0;                  // 2^60

  struct node {
    Time time = std::numeric_limits<Time>::infinity();
    std::int64_t bucket = far;  ///< absolute bucket, or `far`
    index_type next = -1, prev = -1;
  };

  // ---- lists ---------------------------------------------------------------------------------
  std::size_t list_of(const node& q) const noexcept {
    return q.bucket == far ? m_slots : static_cast<std::size_t>(q.bucket) & (m_slots - 1);
  }
  void link(index_type i) noexcept {
    auto& q = m_node[static_cast<std::size_t>(i)];
    const std::size_t where = list_of(q);
    q.prev = -1;
    q.next = m_head[where];
    if (q.next >= 0) m_node[static_cast<std::size_t>(q.next)].prev = i;
    m_head[where] = i;
    if (where < m_slots) ++m_in_slots;
  }
  void unlink(index_type i) noexcept {
    const auto& q = m_node[static_cast<std::size_t>(i)];
    const std::size_t where = list_of(q);
    if (q.prev >= 0) m_node[static_cast<std::size_t>(q.prev)].next = q.next;
    else m_head[where] = q.next;
    if (q.next >= 0) m_node[static_cast<std::size_t>(q.next)].prev = q.prev;
    if (where < m_slots) --m_in_slots;
  }
  /// Link i into the list of its time; an event before the current bucket (predicted at a time
  /// earlier than the current top, e.g. after a thermostat kick) moves the current bucket back.
  void place(index_type i) noexcept {
    auto& q = m_node[static_cast<std::size_t>(i)];
    const Time x = (q.time - m_origin) / m_width;
    if (!(x < Time(far_buckets))) {  // +inf, or too far for the bucket count
      q.bucket = far;
    } else {
      q.bucket = static_cast<std::int64_t>(std::floor(x));
      if (q.bucket < m_cur) m_cur = q.bucket;
    }
    link(i);
  }

  // ---- top -----------------------------------------------------------------------------------
  void find_top() noexcept {
    if (!m_tuned || (++m_calls >= static_cast<long>(m_node.size()) && tune_due())) retune();
    for (;;) {
      if (m_in_slots == 0) { far_top(); return; }
      // walk at most one year; members of later years are skipped
      for (std::size_t walked = 0; walked < m_slots; ++walked, ++m_cur) {
        index_type best = -1;
        Time bt = inf();
        for (index_type i = m_head[static_cast<std::size_t>(m_cur) & (m_slots - 1)]; i >= 0;) {
          const auto& q = m_node[static_cast<std::size_t>(i)];
          ++m_work;
          if (q.bucket == m_cur && (best < 0 || q.time < bt)) { best = i; bt = q.time; }
          i = q.next;
        }
        ++m_work;
        if (best >= 0) {
          m_top = best;
          m_top_time = bt;
          m_top_valid = true;
          return;
        }
      }
      // a whole year empty: jump to the earliest bucket still pending
      std::int64_t first = far;
      for (const auto& q : m_node) first = std::min(first, q.bucket);
      m_cur = first;
    }
  }
  /// Only far (or infinite) times are left: the earliest of them by a scan.
  void far_top() noexcept {
    index_type best = m_head[m_slots];
    for (index_type i = best; i >= 0; i = m_node[static_cast<std::size_t>(i)].next)
      if (m_node[static_cast<std::size_t>(i)].time < m_node[static_cast<std::size_t>(best)].time) best = i;
    m_top = best;
    m_top_time = m_node[static_cast<std::size_t>(best)].time;
    m_top_valid = true;
  }
  bool tune_due() noexcept {
    const bool due = double(m_work) > 6.0 * double(m_calls);
    m_calls = 0;
    m_work = 0;
    return due;
  }
  /// w from the pending times: their mean lead over the earliest, per particle; then every
  /// particle re-linked.
  void retune() noexcept {
    m_tuned = true;
    m_calls = 0;
    m_work = 0;
    Time first = inf();
    for (const auto& q : m_node) first = std::min(first, q.time);
    double lead = 0;
    std::size_t finite = 0;
    for (const auto& q : m_node)
      if (q.time < inf()) { lead += double(q.time - first); ++finite; }
    if (finite == 0) return;
    const double w = lead / double(finite) / double(finite);
    m_origin = first;
    m_width = w > 0 && std::isfinite(w) ? Time(w) : Time(1);
    std::fill(m_head.begin(), m_head.end(), -1);
    m_in_slots = 0;
    m_cur = 0;  // every time is >= first: buckets >= 0
    for (index_type i = size() - 1; i >= 0; --i) place(i);
  }

  std::vector<node> m_node;
  std::vector<index_type> m_head;  ///< m_slots + 1 list heads (the last: the far list)
  std::size_t m_slots = 16;
  std::size_t m_in_slots = 0;
  Time m_width = 1;
  Time m_origin = 0;
  std::int64_t m_cur = 0;
  bool m_tuned = false;
  bool m_top_valid = false;
  index_type m_top = 0;
  Time m_top_time = inf();
  long m_calls = 0;
  long m_work = 0;
};
static_assert(EventCalendar<bucket_calendar<>>);

}  // namespace jampack
