# Misuse that must not compile, each with the static_assert message that names the fix.
# jampack_compile_fail(<name> <source> <regex the compiler output must match>)
function(jampack_compile_fail name src regex)
  add_executable(${name} EXCLUDE_FROM_ALL ${src})
  target_link_libraries(${name} PRIVATE jampack::jampack)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${name})
  set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()

jampack_compile_fail(compile_fail_scene_mixed_scalars scene_mixed_scalars.cpp
                     "the potential's scalar must be the box's scalar")
jampack_compile_fail(compile_fail_aqs_periodic_box aqs_periodic_box.cpp
                     "AQS needs a boundary that can shear")
jampack_compile_fail(compile_fail_neighbor_wrong_dimension neighbor_wrong_dimension.cpp
                     "the neighbor list's dimension must be the box's")
jampack_compile_fail(compile_fail_neighbor_wrong_scalar neighbor_wrong_scalar.cpp
                     "the neighbor list's scalar must be the box's")
# Every protocol checks its arguments first (protocol/concepts.hpp): a swapped minimizer and
# policy, or a policy that is not one, or an observer of the wrong shape, is named at once.
jampack_compile_fail(compile_fail_relax_swapped_arguments relax_swapped_arguments.cpp
                     "the minimizer argument is not a minimizer")
jampack_compile_fail(compile_fail_aqs_shear_swapped_arguments aqs_shear_swapped_arguments.cpp
                     "the minimizer argument is not a minimizer")
jampack_compile_fail(compile_fail_cyclic_shear_not_a_policy cyclic_shear_not_a_policy.cpp
                     "the convergence argument is not a convergence policy")
jampack_compile_fail(compile_fail_jamming_search_swapped_arguments jamming_search_swapped_arguments.cpp
                     "the minimizer argument is not a minimizer")
jampack_compile_fail(compile_fail_isotropic_compression_bad_observer isotropic_compression_bad_observer.cpp
                     "the observer must be callable")
