# chitin_jit: clang in process + ORC LLJIT, with an on-disk object cache.
# LLVM and clang stay PRIVATE: jit_engine.h does not include their headers.
find_package(LLVM 14 REQUIRED CONFIG HINTS /usr/lib/llvm-14/lib/cmake/llvm)
find_package(Clang REQUIRED CONFIG HINTS /usr/lib/llvm-14/lib/cmake/clang)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(chitin_jit STATIC jit_engine.cpp object_cache.cpp jit_controller_sources.cpp)
set_target_properties(chitin_jit PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(chitin_jit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(chitin_jit SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS} ${CLANG_INCLUDE_DIRS})

# The equivalent of `llvm-config --cppflags` (not --cxxflags: that forces
# -std=c++14 -fno-exceptions).
separate_arguments(CHITIN_LLVM_DEFINITIONS NATIVE_COMMAND "${LLVM_DEFINITIONS}")
target_compile_options(chitin_jit PRIVATE ${CHITIN_LLVM_DEFINITIONS})

get_target_property(CHITIN_JIT_EIGEN_DIRS Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET CHITIN_JIT_EIGEN_DIRS 0 CHITIN_JIT_EIGEN_DIR)
target_compile_definitions(chitin_jit PRIVATE
  CHITIN_JIT_CLANG_PATH="${LLVM_TOOLS_BINARY_DIR}/clang++"
  CHITIN_JIT_RUNTIME_INCLUDE_DIR="${CHITIN_SOURCE_DIR}/runtime/include"
  CHITIN_JIT_EIGEN_INCLUDE_DIR="${CHITIN_JIT_EIGEN_DIR}"
  CHITIN_JIT_CHITIN_VERSION="${PROJECT_VERSION}")

# Shared libraries (libclang-cpp.so, libLLVM.so): linking the static archives
# would add minutes of link time and ~100 MB per executable.
target_link_libraries(chitin_jit PRIVATE clang-cpp LLVM)
# jit_controller_sources.cpp: controller classes from C++ source, for the model compiler.
target_link_libraries(chitin_jit PUBLIC chitin_runtime)
