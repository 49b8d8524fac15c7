#pragma once
/// \file
/// Stall detection shared by the minimizers. Progress is either the best residual falling by 1%
/// or the objective falling below its best by more than 16 times its rounding error; a run that
/// shows neither for `window` iterations has reached its round-off floor (or a landscape it
/// cannot descend) and ends `stalled` instead of spinning to the iteration limit. Both measures
/// are needed: while a packing unjams, the energy falls by orders of magnitude while the
/// largest force component stays put for tens of thousands of iterations.

namespace jampack::detail {

template <class S>
class progress_monitor {
 public:
  explicit progress_monitor(long window) : m_window(window) {}
  /// Record iteration `it`; true while progress is being made.
  bool update(long it, S residual, S value, S rounding) {
    if (!m_started) {
      m_started = true;
      m_best_residual = residual;
      m_best_value = value;
      m_last = it;
    } else if (residual < m_best_residual * S(0.99) || value < m_best_value - 16 * rounding) {
      m_last = it;
    }
    if (residual < m_best_residual) m_best_residual = residual;
    if (value < m_best_value) m_best_value = value;
    return it - m_last <= m_window;
  }

 private:
  long m_window;
  bool m_started = false;
  S m_best_residual{0};
  S m_best_value{0};
  long m_last = 0;
};

}  // namespace jampack::detail
