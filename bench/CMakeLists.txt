# Google Benchmark programs: `cmake --build build --target benchmarks`, then build/bin/bench_*.
# They stay out of `all` (Eigen's benchmarks/ do the same) and always build optimized.
find_package(benchmark REQUIRED)
add_custom_target(benchmarks)

set(JAMPACK_BENCH_FLAGS -O3 -DNDEBUG ${JAMPACK_NATIVE_FLAGS})

function(jampack_add_benchmark name src)
  add_executable(${name} EXCLUDE_FROM_ALL ${src})
  target_link_libraries(${name} PRIVATE jampack::jampack benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${JAMPACK_WARNINGS} ${JAMPACK_BENCH_FLAGS})
  add_dependencies(benchmarks ${name})
endfunction()

jampack_add_benchmark(bench_forces scene/bench_forces.cpp)

# The benchmark packings as LAMMPS data files, for bench/lammps/run.sh.
add_executable(bench-write-packing EXCLUDE_FROM_ALL lammps/write_packing.cpp)
target_link_libraries(bench-write-packing PRIVATE jampack::jampack)
target_include_directories(bench-write-packing PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(bench-write-packing PRIVATE ${JAMPACK_WARNINGS} ${JAMPACK_BENCH_FLAGS})
add_dependencies(benchmarks bench-write-packing)
jampack_add_benchmark(bench_aqs protocol/bench_aqs.cpp)
jampack_add_benchmark(bench_newton protocol/bench_newton.cpp)
jampack_add_benchmark(bench_jamming protocol/bench_jamming.cpp)
jampack_add_benchmark(bench_edmd hard_sphere/bench_edmd.cpp)
