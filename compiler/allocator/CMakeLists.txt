# chitin_process_allocator: linked into chitin's own executables only (not
# into libraries, tests of libraries or built experiments), it makes mimalloc
# their malloc (process_allocator.cpp says why). An OBJECT library, so that the
# static constructor that configures it is always linked.
find_package(mimalloc 2.0 CONFIG QUIET)
if(mimalloc_FOUND)
  add_library(chitin_process_allocator OBJECT process_allocator.cpp)
  target_link_libraries(chitin_process_allocator PUBLIC mimalloc)
  set(CHITIN_PROCESS_ALLOCATOR mimalloc CACHE INTERNAL "malloc of chitin's own executables")
else()
  message(WARNING "mimalloc not found (scripts/install-deps.sh installs libmimalloc-dev): "
                  "chitin uses glibc's malloc, and the front end is slower on big files")
  add_library(chitin_process_allocator INTERFACE)
  set(CHITIN_PROCESS_ALLOCATOR system CACHE INTERNAL "malloc of chitin's own executables")
endif()
