// The translation unit that builds the doctest suite's precompiled header (support/precompiled.hpp,
// tests/CMakeLists.txt JAMPACK_TEST_PCH); it defines nothing.
