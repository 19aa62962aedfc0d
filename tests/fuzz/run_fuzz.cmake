# Runs a libFuzzer binary for SECONDS seconds on a fresh scratch corpus made of
# EXAMPLES_DIR/**/*.chitin, the cases MALFORMED_DIR/*/*.chitin and SEED_DIR/*.
# Fails when the fuzzer reports a problem.
foreach(var FUZZER EXAMPLES_DIR MALFORMED_DIR SEED_DIR DICT WORK_DIR SECONDS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_fuzz.cmake: ${var} is not set")
  endif()
endforeach()

set(corpus ${WORK_DIR}/corpus)
set(artifacts ${WORK_DIR}/artifacts)
set(run ${WORK_DIR}/run)  # empty working directory: `include` finds nothing stray
file(REMOVE_RECURSE ${corpus} ${run})
file(MAKE_DIRECTORY ${corpus} ${artifacts} ${run})

file(GLOB_RECURSE examples ${EXAMPLES_DIR}/*.chitin)
file(GLOB malformed ${MALFORMED_DIR}/*/*.chitin)
file(GLOB seeds ${SEED_DIR}/*)
set(count 0)
foreach(f IN LISTS examples malformed seeds)
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_LIST_DIR}/../.. ${f})
  string(MAKE_C_IDENTIFIER "${rel}" name)  # unique flat names: examples_arm_arm_chitin
  configure_file(${f} ${corpus}/${name} COPYONLY)
  math(EXPR count "${count} + 1")
endforeach()
message(STATUS "fuzz corpus: ${count} seed files")

execute_process(
  COMMAND ${FUZZER} -max_total_time=${SECONDS} -timeout=10 -rss_limit_mb=2560 -max_len=16384
          -dict=${DICT} -artifact_prefix=${artifacts}/ -print_final_stats=1 ${corpus}
  WORKING_DIRECTORY ${run}
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "fuzz_frontend failed (exit status ${result}); the input that broke it is in ${artifacts}")
endif()
