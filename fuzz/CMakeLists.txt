# libFuzzer targets for the file readers and the programs' options (docs/reliability.md). Built only with
# -DJAMPACK_BUILD_FUZZERS=ON and clang (libFuzzer ships with clang), e.g.
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DJAMPACK_BUILD_FUZZERS=ON \
#         -DJAMPACK_BUILD_TESTS=OFF -DJAMPACK_BUILD_EXAMPLES=OFF -DJAMPACK_BUILD_BENCHMARKS=OFF
#   cmake --build build-fuzz --target fuzzers
# scripts/fuzz_smoke.sh builds them and runs each on its seed corpus (fuzz/corpus/<name>).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "JAMPACK_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()

set(JAMPACK_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
add_custom_target(fuzzers)

# jampack_add_fuzzer(<name>): fuzz/<name>.cpp, one LLVMFuzzerTestOneInput.
function(jampack_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE jampack::jampack)
  target_compile_options(${name} PRIVATE -O2 -g -fno-omit-frame-pointer ${JAMPACK_WARNINGS} ${JAMPACK_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${JAMPACK_FUZZ_FLAGS})
  add_dependencies(fuzzers ${name})
endfunction()

jampack_add_fuzzer(fuzz_lammps_data)
jampack_add_fuzzer(fuzz_extended_xyz)
# the programs' option parsing and checks (examples/tools/<program>_options.hpp)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
jampack_add_fuzzer(fuzz_options)
target_link_libraries(fuzz_options PRIVATE Boost::program_options)
target_include_directories(fuzz_options PRIVATE ${PROJECT_SOURCE_DIR}/examples/tools)
