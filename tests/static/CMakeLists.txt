# Compile-only conformance checks: every model satisfies its concept, and what must not, does
# not. Building this library is the test.
add_library(jampack_static_checks OBJECT concepts.cpp sizes.cpp)
target_link_libraries(jampack_static_checks PRIVATE jampack::jampack)
target_compile_options(jampack_static_checks PRIVATE ${JAMPACK_WARNINGS})
add_test(NAME static_concepts COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target jampack_static_checks)
