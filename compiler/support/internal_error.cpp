#include "support/internal_error.h"

#include <iostream>

namespace chitin {

void internalError(const char* file, int line, const std::string& message) {
  throw InternalError(std::string(file) + ":" + std::to_string(line) + ": " + message);
}

int runReportingInternalErrors(const std::function<int()>& body) {
  try {
    return body();
  } catch (const InternalError& e) {
    std::cerr << "chitin: internal compiler error: " << e.what() << "\n"
              << "chitin: this is a bug in chitin, not in your file; please report it\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "chitin: internal compiler error: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace chitin
