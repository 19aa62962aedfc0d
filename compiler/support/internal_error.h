// Internal invariants of the compiler, kept apart from user diagnostics: a
// failed CHITIN_ASSERT is a bug in chitin, never a problem in the user's file.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace chitin {

/// Thrown when an internal invariant is broken. The CLI reports it as
/// "internal compiler error" and exits with status 2 (user errors exit 1).
class InternalError : public std::logic_error {
public:
  using std::logic_error::logic_error;
};

[[noreturn]] void internalError(const char* file, int line, const std::string& message);

/// Runs a program's body (the `chitin` command, a built executable): an
/// InternalError or any other escaping exception is printed to stderr as an
/// "internal compiler error" and becomes exit status 2.
int runReportingInternalErrors(const std::function<int()>& body);

}  // namespace chitin

#define CHITIN_ASSERT(cond, message)                                   \
  do {                                                                 \
    if (!(cond)) ::chitin::internalError(__FILE__, __LINE__, (message)); \
  } while (0)
