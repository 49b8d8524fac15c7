#pragma once
/// \file
/// Event calendars of the event-driven MD: one pending event per particle, keyed by its time;
/// the driver asks for the earliest and replaces a particle's time after each event. Events
/// made stale by a partner's collision are not removed: the driver recognises them by the
/// partner's collision count when they surface (lazy invalidation, as in Isobe 1999).

#include <concepts>
#include <cstdint>
#include <limits>
#include <vector>

#include "../core/config.hpp"

namespace jampack {

/// What the EDMD loop asks of a calendar: reset to N particles all at +inf, set the time of one
/// (`update`), and read the earliest (`top`, `top_time`; not const: a calendar may find its
/// minimum lazily, as bucket_calendar does).
template <class C>
concept EventCalendar = requires(C& c, const C& cc, index_type i, typename C::time_type t) {
  c.reset(i);
  c.update(i, t);
  { c.top() } -> std::convertible_to<index_type>;
  { c.top_time() } -> std::convertible_to<typename C::time_type>;
  { cc.time_of(i) } -> std::convertible_to<typename C::time_type>;
};

/// Indexed binary min-heap: O(log N) update, O(1) top. The heap holds (time, particle) pairs
/// contiguously, so sifting reads one cache line per level; `m_slot` maps a particle to its
/// place.
template <class Time = double>
class binary_heap_calendar {
 public:
  using time_type = Time;

  void reset(index_type n) {
    m_heap.resize(static_cast<std::size_t>(n));
    m_slot.resize(static_cast<std::size_t>(n));
    for (index_type i = 0; i < n; ++i) {
      m_heap[static_cast<std::size_t>(i)] = {std::numeric_limits<Time>::infinity(), i};
      m_slot[static_cast<std::size_t>(i)] = i;
    }
  }
  index_type top() const noexcept { return m_heap[0].id; }
  Time top_time() const noexcept { return m_heap[0].time; }
  Time time_of(index_type i) const noexcept { return m_heap[static_cast<std::size_t>(m_slot[static_cast<std::size_t>(i)])].time; }
  index_type size() const noexcept { return static_cast<index_type>(m_heap.size()); }

  void update(index_type i, Time t) noexcept {
    auto s = static_cast<std::size_t>(m_slot[static_cast<std::size_t>(i)]);
    const Time old = m_heap[s].time;
    m_heap[s].time = t;
    if (t < old) sift_up(s);
    else sift_down(s);
  }

  /// Heap order holds (a check for the tests).
  bool valid() const noexcept {
    for (std::size_t s = 1; s < m_heap.size(); ++s)
      if (m_heap[(s - 1) / 2].time > m_heap[s].time) return false;
    for (std::size_t s = 0; s < m_heap.size(); ++s)
      if (static_cast<std::size_t>(m_slot[static_cast<std::size_t>(m_heap[s].id)]) != s) return false;
    return true;
  }

 private:
  struct node {
    Time time;
    index_type id;
  };
  void place(std::size_t s, const node& n) noexcept {
    m_heap[s] = n;
    m_slot[static_cast<std::size_t>(n.id)] = static_cast<index_type>(s);
  }
  void sift_up(std::size_t s) noexcept {
    const node n = m_heap[s];
    while (s > 0) {
      const std::size_t p = (s - 1) / 2;
      if (!(n.time < m_heap[p].time)) break;
      place(s, m_heap[p]);
      s = p;
    }
    place(s, n);
  }
  void sift_down(std::size_t s) noexcept {
    const node n = m_heap[s];
    const std::size_t size = m_heap.size();
    for (;;) {
      std::size_t c = 2 * s + 1;
      if (c >= size) break;
      if (c + 1 < size && m_heap[c + 1].time < m_heap[c].time) ++c;
      if (!(m_heap[c].time < n.time)) break;
      place(s, m_heap[c]);
      s = c;
    }
    place(s, n);
  }
  std::vector<node> m_heap;
  std::vector<index_type> m_slot;
};
static_assert(EventCalendar<binary_heap_calendar<>>);

}  // namespace jampack
