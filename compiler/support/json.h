// JSON text for the machine-readable dumps (`chitin dump ... --json`).
#pragma once

#include <string>
#include <string_view>

namespace chitin {

/// `s` as a JSON string literal: quotes and backslashes escaped, control bytes
/// as \n, \t or \u00NN. Other bytes pass through (sources are checked UTF-8).
inline std::string jsonString(std::string_view s) {
  static const char* const kHex = "0123456789abcdef";
  std::string out = "\"";
  for (char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '"') out += "\\\"";
    else if (c == '\\') out += "\\\\";
    else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (u < 0x20) {
      out += "\\u00";
      out += kHex[u >> 4];
      out += kHex[u & 0xF];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace chitin
