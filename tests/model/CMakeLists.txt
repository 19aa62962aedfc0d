# Model-compiler and example tests: every *_test.cpp here joins one executable.
file(GLOB MODEL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NOT MODEL_TEST_SOURCES OR NOT TARGET chitin_model)
  return()
endif()
add_executable(model_tests ${MODEL_TEST_SOURCES})
target_link_libraries(model_tests PRIVATE chitin_model GTest::gtest_main)
target_compile_definitions(model_tests PRIVATE
  CHITIN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  CHITIN_EXAMPLES_DIR="${CHITIN_SOURCE_DIR}/examples"
  CHITIN_BINARY_DIR="${CMAKE_BINARY_DIR}"
  CHITIN_PROCESS_ALLOCATOR="${CHITIN_PROCESS_ALLOCATOR}")
# `chitin run` uses the JIT by default: its object cache stays in the build tree.
gtest_discover_tests(model_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "CHITIN_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/jit-cache")
# Controller plugins resolve the runtime's symbols from the test executable.
set_target_properties(model_tests PROPERTIES ENABLE_EXPORTS ON)
if(TARGET chitin_test_controller_plugin)
  add_dependencies(model_tests chitin_test_controller_plugin)
  target_compile_definitions(model_tests PRIVATE
    CHITIN_TEST_CONTROLLER_PLUGIN="$<TARGET_FILE:chitin_test_controller_plugin>")
endif()
