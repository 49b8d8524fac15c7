# Installs jampack into a scratch prefix and builds a separate project against it with
# find_package(jampack CONFIG REQUIRED).
add_test(NAME install_and_consume
         COMMAND ${CMAKE_COMMAND}
                 -DJAMPACK_BINARY_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
