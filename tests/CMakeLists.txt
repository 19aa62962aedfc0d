find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(frontend)
add_subdirectory(diagnostics)
add_subdirectory(runtime)
add_subdirectory(model)
add_subdirectory(jit)
add_subdirectory(codegen)
