# A research code using the installed jampack: find_package, the library target, the opt-in
# SIMD target jampack::native, and jampack::mpi where jampack was built with it. The programs
# but mpi_samples are the ones docs/using.md shows.
cmake_minimum_required(VERSION 3.20)
project(jampack_consumer LANGUAGES CXX)
find_package(jampack CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE jampack::jampack)
add_executable(relax_pd_hertzian_2d relax_pd_hertzian_2d.cpp)
target_link_libraries(relax_pd_hertzian_2d PRIVATE jampack::jampack)
add_executable(aqs_with_csv_observer aqs_with_csv_observer.cpp)
target_link_libraries(aqs_with_csv_observer PRIVATE jampack::native)
add_executable(user_potential user_potential.cpp)
target_link_libraries(user_potential PRIVATE jampack::native)
set(programs consumer relax_pd_hertzian_2d aqs_with_csv_observer user_potential)
if(TARGET jampack::mpi)  # jampack was built with JAMPACK_MPI: samples over MPI ranks
  add_executable(mpi_samples mpi_samples.cpp)
  target_link_libraries(mpi_samples PRIVATE jampack::mpi)
  list(APPEND programs mpi_samples)
endif()
foreach(t ${programs})
  target_compile_options(${t} PRIVATE -O2 -Wall -Wextra)
endforeach()
