# A controller plugin built by the tests, as a user would build one: a MODULE
# library that compiles against chitin/controller.h and does not link
# chitin_runtime (it resolves the runtime's symbols from the host executable).
add_library(chitin_test_controller_plugin MODULE test_controller_plugin.cpp)
target_include_directories(chitin_test_controller_plugin PRIVATE ${CHITIN_SOURCE_DIR}/runtime/include)
set_target_properties(chitin_test_controller_plugin PROPERTIES PREFIX "lib" OUTPUT_NAME "chitin_test_controller_plugin")

# The host exports its symbols (-rdynamic) so the plugin can resolve
# chitin::control::registerControllerClass and chitin::Declarations.
set_target_properties(runtime_tests PROPERTIES ENABLE_EXPORTS ON)
add_dependencies(runtime_tests chitin_test_controller_plugin)
target_compile_definitions(runtime_tests PRIVATE
  CHITIN_TEST_CONTROLLER_PLUGIN="$<TARGET_FILE:chitin_test_controller_plugin>")
