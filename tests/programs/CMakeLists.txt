# The command-line programs, run as a user runs them.
if(JAMPACK_BUILD_EXAMPLES)
  foreach(script generate_measure polish bad_input shear_jam shear_jam_bad_input shear_samples reproduce_smoke reproduce_dilatancy scan_summaries readme_example hard_spheres thermal_starts checkpoint_resume determinism study_traces)
    add_test(NAME programs_${script}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                     ${CMAKE_CURRENT_BINARY_DIR}/${script})
  endforeach()
endif()
# native programs against their portable twins (examples/CMakeLists.txt)
if(JAMPACK_BUILD_EXAMPLES AND JAMPACK_NATIVE AND JAMPACK_PORTABLE_TWINS)
  add_test(NAME programs_native_portable
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/native_portable.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                   ${CMAKE_CURRENT_BINARY_DIR}/native_portable)
endif()
# jampack-jam over 2 MPI ranks against 2 threads (issue 13); skipped (exit 77) without MPI.
if(JAMPACK_BUILD_EXAMPLES)
  set(jampack_mpiexec "")
  if(JAMPACK_MPI)
    set(jampack_mpiexec ${MPIEXEC_EXECUTABLE} ${JAMPACK_MPIEXEC_FLAGS})
  endif()
  add_test(NAME mpi_matches_threads
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_matches_threads.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_matches_threads ${jampack_mpiexec})
  set_tests_properties(mpi_matches_threads PROPERTIES SKIP_RETURN_CODE 77 PROCESSORS 2)
endif()
