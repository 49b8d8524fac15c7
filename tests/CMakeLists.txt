find_package(doctest REQUIRED)

add_library(jampack_doctest_main OBJECT support/doctest_main.cpp)
target_link_libraries(jampack_doctest_main PUBLIC doctest::doctest)
target_compile_features(jampack_doctest_main PUBLIC cxx_std_20)

# Tests run optimized (the physics checks relax real packings) but keep assertions on.
set(JAMPACK_TEST_FLAGS -O2 -UNDEBUG)

# jampack_add_test(<name> <source> [extra flags...]): one executable and one CTest test per
# test file.
function(jampack_add_test name src)
  add_executable(${name} ${src} $<TARGET_OBJECTS:jampack_doctest_main>)
  target_link_libraries(${name} PRIVATE jampack::jampack doctest::doctest)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${JAMPACK_WARNINGS} ${JAMPACK_TEST_FLAGS} ${ARGN})
  add_test(NAME ${name} COMMAND ${name})
endfunction()

file(GLOB_RECURSE JAMPACK_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.test.cpp)
foreach(src ${JAMPACK_TEST_SOURCES})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${src})
  string(REPLACE ".test.cpp" "" rel ${rel})
  string(REPLACE "/" "_" name ${rel})
  jampack_add_test(test_${name} ${src})
endforeach()

# The suite builds portable (no -march): the generic loop everywhere, as a reference. The
# programs and benchmarks build with -march=native (JAMPACK_NATIVE) and run the SIMD kernel,
# so its physics is tested again in that build: forces against the energy, and the packed
# kernel against the generic loop.
if(JAMPACK_NATIVE)
  foreach(rel scene/forces scene/packed_kernel)
    string(REPLACE "/" "_" name ${rel})
    jampack_add_test(test_native_${name} ${CMAKE_CURRENT_SOURCE_DIR}/${rel}.test.cpp ${JAMPACK_NATIVE_FLAGS})
  endforeach()
endif()

add_subdirectory(static)
add_subdirectory(compile_fail)
add_subdirectory(programs)
add_subdirectory(consumer)
add_subdirectory(headers)
