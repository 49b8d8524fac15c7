#pragma once
/// \file
/// Build-wide switches and the index type. Included by every jampack header.

#include <cstdint>

#if defined(_MSC_VER)
#define JAMPACK_NO_UNIQUE_ADDRESS [[msvc::no_unique_address]]
#else
/// Empty policies (monodisperse, all_pairs, null_observer) occupy no bytes inside a scene.
#define JAMPACK_NO_UNIQUE_ADDRESS [[no_unique_address]]
#endif

#if defined(_MSC_VER)
#define JAMPACK_ALWAYS_INLINE __forceinline
#else
/// For the lane math the pair kernel calls per column: a call would spill its 32 vector
/// registers (all caller-saved), which costs more than the math.
#define JAMPACK_ALWAYS_INLINE [[gnu::always_inline]] inline
#endif

namespace jampack {

/// Particle index. 32 bits: 2^31 particles is far beyond what one core can relax, and halving the
/// neighbor-list footprint matters more than the range.
using index_type = std::int32_t;

}  // namespace jampack
