# libFuzzer target for the front end (only in the fuzz configuration:
#   CXX=clang++-14 CC=clang-14 cmake -S . -B build-fuzz -G Ninja -DCHITIN_FUZZ=ON).
# The top-level CMakeLists already adds -fsanitize=fuzzer-no-link,address,undefined
# to everything; the target itself links libFuzzer's main.

add_executable(fuzz_frontend fuzz_frontend.cpp)
target_link_libraries(fuzz_frontend PRIVATE chitin_frontend)
target_link_options(fuzz_frontend PRIVATE -fsanitize=fuzzer)

# 30 seconds of fuzzing from a seed corpus: the repo's examples/**/*.chitin and
# the malformed-input corpus tests/malformed/*/*.chitin (copied into a scratch
# corpus at test time, never committed twice) plus the seeds in corpus/. Any
# crash, sanitizer report, leak or timeout fails the test.
add_test(NAME fuzz_frontend_30s
  COMMAND ${CMAKE_COMMAND}
    -DFUZZER=$<TARGET_FILE:fuzz_frontend>
    -DEXAMPLES_DIR=${CHITIN_SOURCE_DIR}/examples
    -DMALFORMED_DIR=${CHITIN_SOURCE_DIR}/tests/malformed
    -DSEED_DIR=${CMAKE_CURRENT_SOURCE_DIR}/corpus
    -DDICT=${CMAKE_CURRENT_SOURCE_DIR}/chitin.dict
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/fuzz_frontend_30s
    -DSECONDS=30
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.cmake)
set_tests_properties(fuzz_frontend_30s PROPERTIES TIMEOUT 300)
