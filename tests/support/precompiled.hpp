#pragma once
// The precompiled header of the doctest executables (tests/CMakeLists.txt, JAMPACK_TEST_PCH):
// the third-party and standard headers that nearly every test file reaches, parsed once per
// build instead of once per test file (about 3.8 s of each file's compile at -O2, more under
// the sanitizers: docs/reliability.md, "CI"). Only headers outside jampack: each test file
// still includes the jampack headers it uses, so a missing include fails as before (and
// tests/headers compiles every jampack header alone, without this).

#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#ifdef JAMPACK_HAS_QUAD
#include <boost/multiprecision/float128.hpp>
#endif
