#pragma once
/// \file
/// Internal invariants: checked in debug builds only. Define JAMPACK_ASSERT before including
/// jampack to route them elsewhere.

#ifndef JAMPACK_ASSERT
#ifdef NDEBUG
#define JAMPACK_ASSERT(cond) ((void)0)
#else
#include <cassert>
#define JAMPACK_ASSERT(cond) assert(cond)
#endif
#endif
