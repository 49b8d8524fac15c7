cmake_minimum_required(VERSION 3.20)
project(jampack VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only, policy-templated athermal simulations of frictionless soft spheres")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(JAMPACK_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(JAMPACK_TOP_LEVEL ON)
endif()
option(JAMPACK_BUILD_TESTS "Build the doctest suite" ${JAMPACK_TOP_LEVEL})
option(JAMPACK_BUILD_EXAMPLES "Build the example programs" ${JAMPACK_TOP_LEVEL})
option(JAMPACK_BUILD_BENCHMARKS "Build the Google Benchmark programs (target: benchmarks)" ${JAMPACK_TOP_LEVEL})
option(JAMPACK_SANITIZE "Build the doctest suite with AddressSanitizer and UndefinedBehaviorSanitizer (-O1 -g1; docs/reliability.md)" OFF)
option(JAMPACK_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only; docs/reliability.md)" OFF)
option(JAMPACK_NATIVE "Compile examples, benchmarks and the native test target with -march=native (the SIMD force kernel)" ON)
option(JAMPACK_TEST_NATIVE "Build the whole doctest suite with -march=native: the SIMD kernel path of every test (CI runs it under the sanitizers)" OFF)
option(JAMPACK_PORTABLE_TWINS "With JAMPACK_NATIVE: also build <program>-portable without -march, for tests/programs/native_portable.sh" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

include(GNUInstallDirs)
add_library(jampack INTERFACE)
add_library(jampack::jampack ALIAS jampack)
target_include_directories(jampack INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(jampack INTERFACE cxx_std_20)
target_link_libraries(jampack INTERFACE Eigen3::Eigen Threads::Threads)

# jampack::native: the library plus -march=native, so that a research code's scenes run the SIMD
# force kernel (scene::kernel_name() says avx512 or avx2 instead of generic). GCC 12's AVX-512
# intrinsics make -Wmaybe-uninitialized report false positives at every inlined use (gone in GCC
# 13); the target silences that warning for GCC < 13 only. The flags are evaluated in the
# consumer's build, for the consumer's compiler and machine.
add_library(jampack_native INTERFACE)
add_library(jampack::native ALIAS jampack_native)
set_target_properties(jampack_native PROPERTIES EXPORT_NAME native)
target_link_libraries(jampack_native INTERFACE jampack)
target_compile_options(jampack_native INTERFACE
  $<$<OR:$<CXX_COMPILER_ID:GNU>,$<CXX_COMPILER_ID:Clang>>:-march=native>
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-maybe-uninitialized>)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(JAMPACK_WARNINGS -Wall -Wextra -Wpedantic)
# -march=native for the programs, benchmarks and the native tests. GCC 12's AVX-512 intrinsics
# pass _mm512_undefined_pd() as the merge operand of unmasked forms, which -Wmaybe-uninitialized
# reports at every inlined use (a false positive, gone in GCC 13). core/simd.hpp silences it for
# jampack's lanes; Eigen's AVX-512 packets, inlined through max |f| in the minimizers, still
# trigger it.
set(JAMPACK_NATIVE_FLAGS)
if(JAMPACK_NATIVE)
  set(JAMPACK_NATIVE_FLAGS -march=native)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    list(APPEND JAMPACK_NATIVE_FLAGS -Wno-maybe-uninitialized)
  endif()
endif()

# jampack::quad: the library plus the quad scalar (core/quad.hpp: Boost's float128 over
# libquadmath). Optional and separate, so that the header-only library and consumers without
# libquadmath are unaffected: only code that links jampack::quad gets -lquadmath and the
# definition JAMPACK_HAS_QUAD (which the tests and programs use to add quad to their scalars).
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_LIBRARIES quadmath)
set(CMAKE_REQUIRED_INCLUDES ${Boost_INCLUDE_DIRS})
check_cxx_source_compiles([=[
#include <boost/multiprecision/float128.hpp>
int main() { boost::multiprecision::float128 a = 2; return sqrt(a) > 1 ? 0 : 1; }
]=] JAMPACK_QUADMATH_LINKS)
unset(CMAKE_REQUIRED_LIBRARIES)
unset(CMAKE_REQUIRED_INCLUDES)
option(JAMPACK_QUAD "Define jampack::quad and build the tests and programs with the quad scalar (needs Boost and libquadmath)"
       ${JAMPACK_QUADMATH_LINKS})
if(JAMPACK_QUAD AND NOT JAMPACK_QUADMATH_LINKS)
  message(FATAL_ERROR "JAMPACK_QUAD is ON but Boost's float128 with libquadmath does not compile and link here")
endif()
set(JAMPACK_EXPORTED_TARGETS jampack jampack_native)
if(JAMPACK_QUAD)
  add_library(jampack_quad INTERFACE)
  add_library(jampack::quad ALIAS jampack_quad)
  set_target_properties(jampack_quad PROPERTIES EXPORT_NAME quad)
  target_link_libraries(jampack_quad INTERFACE jampack quadmath)
  target_compile_definitions(jampack_quad INTERFACE JAMPACK_HAS_QUAD=1)
  list(APPEND JAMPACK_EXPORTED_TARGETS jampack_quad)
endif()

# jampack::mpi: samples over the ranks of an MPI job (protocol/mpi_samples.hpp: Boost.MPI over
# Debian's OpenMPI). Optional and separate like jampack::quad: the library needs no MPI; only
# code that links jampack::mpi gets Boost.MPI, MPI and the definition JAMPACK_HAS_MPI (which
# jampack-jam and the MPI tests use). ON by default where both are found.
find_package(MPI QUIET COMPONENTS CXX)
find_package(Boost 1.74 QUIET COMPONENTS mpi)
set(JAMPACK_MPI_FOUND OFF)
if(MPI_CXX_FOUND AND TARGET Boost::mpi)
  set(JAMPACK_MPI_FOUND ON)
endif()
option(JAMPACK_MPI "Define jampack::mpi and build jampack-jam and the MPI tests with it (needs libboost-mpi-dev and an MPI)"
       ${JAMPACK_MPI_FOUND})
set(jampack_mpi_cxx "not found")
set(jampack_boost_mpi "not found")
if(MPI_CXX_FOUND)
  set(jampack_mpi_cxx "found")
endif()
if(TARGET Boost::mpi)
  set(jampack_boost_mpi "found")
endif()
set(jampack_mpi_found_text "MPI for C++ ${jampack_mpi_cxx}, Boost.MPI ${jampack_boost_mpi}")
if(JAMPACK_MPI AND NOT JAMPACK_MPI_FOUND)
  message(FATAL_ERROR "JAMPACK_MPI is ON but ${jampack_mpi_found_text} (apt-get install libboost-mpi-dev openmpi-bin)")
endif()
if(JAMPACK_MPI)
  message(STATUS "jampack: JAMPACK_MPI ON (${jampack_mpi_found_text}): jampack::mpi, jampack-jam over MPI ranks")
  add_library(jampack_mpi INTERFACE)
  add_library(jampack::mpi ALIAS jampack_mpi)
  set_target_properties(jampack_mpi PROPERTIES EXPORT_NAME mpi)
  target_link_libraries(jampack_mpi INTERFACE jampack Boost::mpi MPI::MPI_CXX)
  target_compile_definitions(jampack_mpi INTERFACE JAMPACK_HAS_MPI=1)
  list(APPEND JAMPACK_EXPORTED_TARGETS jampack_mpi)
else()
  message(STATUS "jampack: JAMPACK_MPI OFF (${jampack_mpi_found_text}): no jampack::mpi, jampack-jam runs on threads only")
endif()

# ---- install and package export: find_package(jampack CONFIG REQUIRED) ----
include(CMakePackageConfigHelpers)
install(TARGETS ${JAMPACK_EXPORTED_TARGETS} EXPORT jampackTargets)
install(DIRECTORY include/jampack DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT jampackTargets NAMESPACE jampack:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/jampack)
configure_package_config_file(cmake/jampackConfig.cmake.in
  ${PROJECT_BINARY_DIR}/jampackConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/jampack)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/jampackConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/jampackConfig.cmake ${PROJECT_BINARY_DIR}/jampackConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/jampack)

if(JAMPACK_BUILD_EXAMPLES)
  find_package(Boost 1.74 REQUIRED COMPONENTS program_options)  # the programs' options; the library needs no Boost
  add_subdirectory(examples)
endif()
if(JAMPACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(JAMPACK_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(JAMPACK_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# ---- API reference: cmake --build build --target docs (Doxygen over the /// comments) ----
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND AND JAMPACK_TOP_LEVEL)
  set(DOXYGEN_PROJECT_NAME jampack)
  set(DOXYGEN_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/docs)
  set(DOXYGEN_GENERATE_LATEX NO)
  set(DOXYGEN_RECURSIVE YES)
  set(DOXYGEN_EXCLUDE_SYMBOLS detail)
  set(DOXYGEN_WARN_IF_UNDOCUMENTED NO)  # private helpers carry no /// brief by design
  set(DOXYGEN_WARN_AS_ERROR NO)
  set(DOXYGEN_QUIET YES)
  set(DOXYGEN_STRIP_FROM_INC_PATH ${PROJECT_SOURCE_DIR}/include)
  set(DOXYGEN_STRIP_FROM_PATH ${PROJECT_SOURCE_DIR}/include)
  doxygen_add_docs(docs ${PROJECT_SOURCE_DIR}/include COMMENT "API reference in build/docs/html")
endif()
