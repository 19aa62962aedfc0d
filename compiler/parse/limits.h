// Limits on what the parser accepts. Inputs beyond them get a clear error,
// never a crash or a hang (deep nesting would otherwise overflow the stack of
// ANTLR's recursive-descent parser and of every later recursive pass).
#pragma once

#include <cstddef>

namespace chitin::parse_limits {

inline constexpr std::size_t kMaxSourceBytes = 64u * 1024u * 1024u;  // per file
inline constexpr int kMaxNesting = 200;           // block levels; bracket/prefix-operator levels
inline constexpr int kMaxExpressionDepth = 1000;  // operators chained in one expression
inline constexpr int kMaxSyntaxErrors = 5;        // per file, then parsing stops

}  // namespace chitin::parse_limits
