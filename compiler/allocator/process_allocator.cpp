// The allocator of chitin's own executables (the `chitin` command, the
// front-end benchmarks): mimalloc in place of glibc's malloc, asked to back
// its heap with transparent huge pages.
//
// Why: the front end of a big description makes a few hundred MB of small
// AST nodes. With 4 KiB pages, every first touch of a page is a fault, and on
// virtual machines a fault costs ~10 us: a 100,000-line file spent over a
// second in faults alone. 2 MiB pages make that ~500 times fewer faults
// (docs/performance.md, "Front end").
//
// Linking this object is the whole mechanism: the executable then needs
// libmimalloc.so, whose malloc/free/new/delete the dynamic linker binds for
// every library in the process (LLVM, ANTLR, generated code, plugins), ahead
// of glibc's. A user's MIMALLOC_LARGE_OS_PAGES=0 still turns huge pages off.
#include <mimalloc.h>

#include <cstring>

namespace {

// Runs from .preinit_array: before any shared library's constructor, so also
// before mimalloc's own, which reads its options and makes its first heap.
// (From a constructor of this executable, the option would come too late for
// the heap that the libraries' constructors already made, and the front end
// of a big file would fault in almost twice as many pages.) Setting the option
// here marks it as given, so the environment is checked by hand to let a
// user's MIMALLOC_LARGE_OS_PAGES decide. (In the environment given to this
// function: getenv may not work yet this early.)
void preferHugePages(int, char**, char** environment) {
  static constexpr char kOption[] = "MIMALLOC_LARGE_OS_PAGES=";
  for (char** e = environment; e != nullptr && *e != nullptr; ++e)
    if (std::strncmp(*e, kOption, sizeof kOption - 1) == 0) return;
  mi_option_set_enabled(mi_option_large_os_pages, true);
}

// Only an executable may have a .preinit_array: this object is linked into
// executables only (see CMakeLists.txt).
__attribute__((section(".preinit_array"), used)) void (*const prefer_huge_pages)(int, char**, char**) = preferHugePages;

}  // namespace
