#include "support/internal_error.h"

namespace chitin {

void internalError(const char* file, int line, const std::string& message) {
  throw InternalError(std::string(file) + ":" + std::to_string(line) + ": " + message);
}

}  // namespace chitin
