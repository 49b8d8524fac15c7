add_test(NAME docs_using_examples COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_using.sh ${PROJECT_SOURCE_DIR})
