# Every shell command shown in README.md and docs/*.md runs, with chitin as
# built here, so the examples cannot rot (doc_commands.cpp says how commands
# are found, what they may exit with, and which cannot run here).
add_executable(doc_commands doc_commands.cpp)
add_test(NAME docs.commands COMMAND doc_commands $<TARGET_FILE:chitin> ${CHITIN_SOURCE_DIR})
set_tests_properties(docs.commands PROPERTIES TIMEOUT 600 LABELS docs)
target_include_directories(doc_commands PRIVATE ${CHITIN_SOURCE_DIR}/tests/diagnostics)  # runner_text.h
