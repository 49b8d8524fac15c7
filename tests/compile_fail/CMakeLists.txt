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
