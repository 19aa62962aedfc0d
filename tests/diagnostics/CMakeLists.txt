# Golden diagnostic tests: one CTest test per *.chitin file in this folder,
# running `chitin check` on it and comparing the diagnostics with the
# `// expect:` lines written in the file (see README.md). Files under inputs/
# are only included by the cases, never run on their own.
add_executable(diagnostic_golden golden_runner.cpp)

file(GLOB DIAGNOSTIC_CASES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.chitin)
foreach(case ${DIAGNOSTIC_CASES})
  get_filename_component(name ${case} NAME_WE)
  add_test(NAME diagnostics.${name}
           COMMAND diagnostic_golden $<TARGET_FILE:chitin> ${case})
endforeach()
