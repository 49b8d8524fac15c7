#pragma once
/// \file
/// The observer that observes nothing. Protocols test for it with `if constexpr` and skip all
/// bookkeeping, so a run without an observer pays nothing for the possibility.

#include <type_traits>

namespace jampack {

struct null_observer {
  template <class... Args>
  constexpr void operator()(const Args&...) const noexcept {}
};

template <class O>
inline constexpr bool is_null_observer_v = std::is_same_v<std::remove_cvref_t<O>, null_observer>;

}  // namespace jampack
