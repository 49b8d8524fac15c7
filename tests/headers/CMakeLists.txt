# Every public header compiles when included alone: one generated translation unit per header
# under include/jampack, compiled into one object library. Building it is the test.
file(GLOB_RECURSE JAMPACK_PUBLIC_HEADERS CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
     ${PROJECT_SOURCE_DIR}/include/jampack/*.hpp)
if(NOT JAMPACK_SPECTRA_INCLUDE_DIR)
  list(REMOVE_ITEM JAMPACK_PUBLIC_HEADERS jampack/observables/linear_response.hpp)  # needs Spectra
endif()
if(NOT JAMPACK_QUAD)
  list(REMOVE_ITEM JAMPACK_PUBLIC_HEADERS jampack/core/quad.hpp)  # needs libquadmath
endif()
if(NOT JAMPACK_MPI)
  list(REMOVE_ITEM JAMPACK_PUBLIC_HEADERS jampack/protocol/mpi_samples.hpp)  # needs Boost.MPI and MPI
endif()
set(header_units)
foreach(header ${JAMPACK_PUBLIC_HEADERS})
  string(MAKE_C_IDENTIFIER ${header} id)
  set(unit ${CMAKE_CURRENT_BINARY_DIR}/alone/${id}.cpp)
  file(GENERATE OUTPUT ${unit} CONTENT "#include <${header}>\n#include <${header}>  // and twice\n")
  list(APPEND header_units ${unit})
endforeach()
add_library(jampack_headers_alone OBJECT EXCLUDE_FROM_ALL ${header_units})
target_link_libraries(jampack_headers_alone PRIVATE ${JAMPACK_TEST_LIBRARY} $<$<BOOL:${JAMPACK_MPI}>:jampack::mpi>)
target_compile_options(jampack_headers_alone PRIVATE ${JAMPACK_WARNINGS} -fsyntax-only)
add_test(NAME headers_compile_alone
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target jampack_headers_alone)
