find_package(doctest REQUIRED)

add_library(jampack_doctest_main OBJECT support/doctest_main.cpp)
target_link_libraries(jampack_doctest_main PUBLIC doctest::doctest)
target_compile_features(jampack_doctest_main PUBLIC cxx_std_20)
# doctest::Approx compares any type explicitly convertible to double (quad, in double)
target_compile_definitions(jampack_doctest_main PUBLIC DOCTEST_CONFIG_INCLUDE_TYPE_TRAITS)

# Tests run optimized (the physics checks relax real packings) but keep assertions on.
set(JAMPACK_TEST_FLAGS -O2 -UNDEBUG)
# JAMPACK_SANITIZE: the same suite under AddressSanitizer and UndefinedBehaviorSanitizer. -O1
# keeps the physics tests fast enough for CI while the reports keep their file and line numbers
# (-g1: line tables only, without the variables' debug information of -g, which took a third of
# each file's compile and made objects 3.5x larger); every finding aborts the test
# (-fno-sanitize-recover), so a clean run means no finding at all. The physics tests run in
# double only there (JAMPACK_TEST_DOUBLE_ONLY, support/scalars.hpp; the readers and writers in
# every scalar): the release suite runs them in every scalar.
set(JAMPACK_SANITIZE_FLAGS)
if(JAMPACK_SANITIZE)
  set(JAMPACK_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  set(JAMPACK_TEST_FLAGS -O1 -g1 -UNDEBUG -DJAMPACK_TEST_DOUBLE_ONLY ${JAMPACK_SANITIZE_FLAGS})
  target_compile_options(jampack_doctest_main PRIVATE -O1 -g1 ${JAMPACK_SANITIZE_FLAGS})
endif()

# JAMPACK_TEST_NATIVE: every test on the SIMD kernel path (-march=native), the energy checks
# with tolerances from the conditioning (docs/performance.md); the native twins below are then
# the suite itself.
if(JAMPACK_TEST_NATIVE)
  list(APPEND JAMPACK_TEST_FLAGS -march=native)
  # GCC 12 reports its own AVX-512 intrinsics (inlined from Eigen's packets) as reading
  # uninitialized vectors, "maybe" at -O2 and for certain at -O1 (the sanitizer build): the false
  # positive fixed in GCC 13, as for the programs (top-level CMakeLists.txt)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    list(APPEND JAMPACK_TEST_FLAGS -Wno-maybe-uninitialized -Wno-uninitialized)
  endif()
endif()

# ASan's use-after-return check moves locals to a fake stack that does not keep the 64-byte
# alignment of AVX-512 vectors: with -march=native, GCC 12's aligned spills there crash
# (SIGSEGV in scene::packed_sizes<lanes_avx512> and in a vector<long double> from an
# initializer list, both clean with the check off; the known ASan/AVX-512 fake-stack defect). The
# native sanitizer suite runs without that one check.
set(JAMPACK_ASAN_USE_AFTER_RETURN 1)
if(JAMPACK_TEST_NATIVE)
  set(JAMPACK_ASAN_USE_AFTER_RETURN 0)
endif()

# With JAMPACK_QUAD the tests link jampack::quad, and support/scalars.hpp adds quad to the
# scalars of the physics tests.
set(JAMPACK_TEST_LIBRARY jampack::jampack)
if(JAMPACK_QUAD)
  set(JAMPACK_TEST_LIBRARY jampack::quad)
endif()

# JAMPACK_TEST_PCH: the test files share one precompiled header (support/precompiled.hpp:
# doctest, Eigen, the standard library, Boost's float128 with quad), built once by
# jampack_test_pch with the tests' own flags and reused by every test of those flags (the
# native twins below, with extra flags, compile without it).
option(JAMPACK_TEST_PCH "Compile the doctest suite with one shared precompiled header of its third-party includes" ON)
if(JAMPACK_TEST_PCH)
  add_library(jampack_test_pch OBJECT support/precompiled.cpp)
  target_link_libraries(jampack_test_pch PRIVATE ${JAMPACK_TEST_LIBRARY} doctest::doctest)
  target_compile_definitions(jampack_test_pch PRIVATE DOCTEST_CONFIG_INCLUDE_TYPE_TRAITS)
  target_include_directories(jampack_test_pch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(jampack_test_pch PRIVATE ${JAMPACK_WARNINGS} ${JAMPACK_TEST_FLAGS})
  target_precompile_headers(jampack_test_pch PRIVATE support/precompiled.hpp)
endif()

# jampack_add_test(<name> <source> [extra flags...]): one executable and one CTest test per
# test file.
function(jampack_add_test name src)
  add_executable(${name} ${src} $<TARGET_OBJECTS:jampack_doctest_main>)
  target_link_libraries(${name} PRIVATE ${JAMPACK_TEST_LIBRARY} doctest::doctest)
  target_compile_definitions(${name} PRIVATE DOCTEST_CONFIG_INCLUDE_TYPE_TRAITS)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${JAMPACK_WARNINGS} ${JAMPACK_TEST_FLAGS} ${ARGN})
  if(JAMPACK_TEST_PCH AND NOT ARGN)
    target_precompile_headers(${name} REUSE_FROM jampack_test_pch)
  endif()
  target_link_options(${name} PRIVATE ${JAMPACK_SANITIZE_FLAGS})
  add_test(NAME ${name} COMMAND ${name})
  if(JAMPACK_SANITIZE)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT
      "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=${JAMPACK_ASAN_USE_AFTER_RETURN};UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  endif()
endfunction()

file(GLOB_RECURSE JAMPACK_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.test.cpp)
# linear response (observables/linear_response.hpp) needs Spectra, header-only (libspectra-dev)
find_path(JAMPACK_SPECTRA_INCLUDE_DIR Spectra/SymEigsShiftSolver.h)
if(NOT JAMPACK_SPECTRA_INCLUDE_DIR)
  message(WARNING "Spectra (libspectra-dev) not found: the linear-response test is not built")
  list(REMOVE_ITEM JAMPACK_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/observables/linear_response.test.cpp)
endif()
foreach(src ${JAMPACK_TEST_SOURCES})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${src})
  string(REPLACE ".test.cpp" "" rel ${rel})
  string(REPLACE "/" "_" name ${rel})
  jampack_add_test(test_${name} ${src})
endforeach()

# The suite builds portable (no -march): the generic loop everywhere, as a reference. The
# programs and benchmarks build with -march=native (JAMPACK_NATIVE) and run the SIMD kernel,
# so its physics is tested again in that build: forces against the energy, the packed kernel
# against the generic loop, and the lanes' compensated sums against their bound.
if(JAMPACK_NATIVE AND NOT JAMPACK_TEST_NATIVE)
  foreach(rel scene/forces scene/packed_kernel scene/threaded_evaluation core/simd neighbor/neighbor_lists)
    string(REPLACE "/" "_" name ${rel})
    jampack_add_test(test_native_${name} ${CMAKE_CURRENT_SOURCE_DIR}/${rel}.test.cpp ${JAMPACK_NATIVE_FLAGS})
  endforeach()
endif()

# How the MPI tests start 2 ranks: mpiexec -n 2, and --oversubscribe under Open MPI, which
# otherwise refuses more ranks than cores (CI's machines may have fewer than 2).
if(JAMPACK_MPI)
  execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE jampack_mpiexec_version ERROR_QUIET)
  set(JAMPACK_MPIEXEC_FLAGS ${MPIEXEC_NUMPROC_FLAG} 2 ${MPIEXEC_PREFLAGS})
  if(jampack_mpiexec_version MATCHES "Open MPI|OpenRTE")
    list(APPEND JAMPACK_MPIEXEC_FLAGS --oversubscribe)
  endif()
endif()

# Samples over MPI ranks (protocol/mpi_samples.hpp): its own main (MPI at thread level funneled),
# run by mpirun with 2 ranks. Not in the sanitizer build: Open MPI's own allocations that it
# never frees would fail LeakSanitizer.
if(JAMPACK_MPI AND NOT JAMPACK_SANITIZE)
  add_executable(test_protocol_mpi_samples protocol/mpi_samples.mpi.cpp)
  target_link_libraries(test_protocol_mpi_samples PRIVATE ${JAMPACK_TEST_LIBRARY} jampack::mpi doctest::doctest)
  target_compile_definitions(test_protocol_mpi_samples PRIVATE DOCTEST_CONFIG_INCLUDE_TYPE_TRAITS)
  target_include_directories(test_protocol_mpi_samples PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(test_protocol_mpi_samples PRIVATE ${JAMPACK_WARNINGS} ${JAMPACK_TEST_FLAGS})
  if(MPIEXEC_EXECUTABLE)
    add_test(NAME test_protocol_mpi_samples
             COMMAND ${MPIEXEC_EXECUTABLE} ${JAMPACK_MPIEXEC_FLAGS} $<TARGET_FILE:test_protocol_mpi_samples> ${MPIEXEC_POSTFLAGS})
  else()  # the libraries without the launcher: skipped, saying so
    add_test(NAME test_protocol_mpi_samples
             COMMAND sh -c "echo 'SKIP: no mpiexec found (apt-get install openmpi-bin and reconfigure)'; exit 77")
  endif()
  # Open MPI refuses to run as root (CI) unless both are set
  set_tests_properties(test_protocol_mpi_samples PROPERTIES
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1" PROCESSORS 2 SKIP_RETURN_CODE 77)
endif()

add_subdirectory(static)
add_subdirectory(compile_fail)
add_subdirectory(programs)
add_subdirectory(consumer)
add_subdirectory(headers)
add_subdirectory(docs)
add_subdirectory(docs_examples)
