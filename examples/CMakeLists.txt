# Example programs. The tools in tools/ are the command-line programs of jampack
# (jampack-generate, jampack-measure, ...); the numbered folders are short examples for the docs.

set(JAMPACK_EXAMPLE_FLAGS -O3 -DNDEBUG ${JAMPACK_NATIVE_FLAGS})

function(jampack_add_program name src)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE $<IF:$<BOOL:${JAMPACK_QUAD}>,jampack::quad,jampack::jampack> Boost::program_options)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tools)
  target_compile_options(${name} PRIVATE ${JAMPACK_WARNINGS} ${JAMPACK_EXAMPLE_FLAGS})
endfunction()

jampack_add_program(jampack-generate tools/generate.cpp)
jampack_add_program(jampack-measure tools/measure.cpp)
jampack_add_program(example-scene-pressure 01_scene_pressure/main.cpp)
jampack_add_program(jampack-shear tools/shear.cpp)
# quad with every potential, not only harmonic (tools/cli.hpp): the near-jamming route of
# docs/stability.md (jampack-shear at constant pressure, jampack-measure)
target_compile_definitions(jampack-shear PRIVATE JAMPACK_QUAD_EVERY_POTENTIAL)
target_compile_definitions(jampack-measure PRIVATE JAMPACK_QUAD_EVERY_POTENTIAL)
jampack_add_program(jampack-jam tools/jam.cpp)
jampack_add_program(jampack-polish tools/polish.cpp)
if(JAMPACK_MPI)  # its samples over the ranks when started by mpirun (tools/mpi_job.hpp)
  target_link_libraries(jampack-jam PRIVATE jampack::mpi)
endif()
jampack_add_program(trace-relaxation studies/trace_relaxation.cpp)
jampack_add_program(trace-annealing studies/trace_annealing.cpp)
jampack_add_program(trace-jamming studies/trace_jamming.cpp)
jampack_add_program(power-law-search studies/power_law_search.cpp)
jampack_add_program(fire-time-step studies/fire_time_step.cpp)
jampack_add_program(jampack-hs tools/hs.cpp)
# Portable twins of the five programs: compiled without -march, so they run the generic force
# loop where the programs run the SIMD kernel (and no FMA contraction anywhere);
# tests/programs/native_portable.sh checks that the two builds agree to the tolerances it states
# (docs/reliability.md). Double and long double only (no quad: its instantiations are the
# slowest part of the build).
if(JAMPACK_NATIVE AND JAMPACK_PORTABLE_TWINS)
  foreach(p generate measure shear jam hs)
    add_executable(jampack-${p}-portable tools/${p}.cpp)
    target_link_libraries(jampack-${p}-portable PRIVATE jampack::jampack Boost::program_options)
    target_include_directories(jampack-${p}-portable PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tools)
    target_compile_options(jampack-${p}-portable PRIVATE ${JAMPACK_WARNINGS} -O3 -DNDEBUG)
  endforeach()
endif()
# G from linear response against the AQS slope (docs/stability.md); needs Spectra (libspectra-dev)
find_path(JAMPACK_SPECTRA_INCLUDE_DIR Spectra/SymEigsShiftSolver.h)
if(JAMPACK_SPECTRA_INCLUDE_DIR)
  jampack_add_program(linear-response studies/linear_response.cpp)
  target_include_directories(linear-response PRIVATE ${JAMPACK_SPECTRA_INCLUDE_DIR})
endif()
