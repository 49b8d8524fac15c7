# The command-line programs, run as a user runs them.
if(JAMPACK_BUILD_EXAMPLES)
  foreach(script generate_measure bad_input shear_jam shear_jam_bad_input shear_samples reproduce_smoke readme_example hard_spheres checkpoint_resume determinism)
    add_test(NAME programs_${script}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                     ${CMAKE_CURRENT_BINARY_DIR}/${script})
  endforeach()
endif()
