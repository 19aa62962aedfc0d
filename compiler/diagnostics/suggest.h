// "Did you mean ...?" suggestions by edit distance.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "diagnostics/diagnostics.h"

namespace chitin {

/// Levenshtein distance (insert, delete, substitute, and swap of neighbours), ASCII case-insensitive.
std::size_t editDistance(std::string_view a, std::string_view b);

/// The candidate nearest to `name`, if it is close enough to be a plausible typo
/// (distance at most max(1, len/3)). Ties go to the first candidate.
std::optional<std::string> nearest(std::string_view name, const std::vector<std::string>& candidates);

/// For an unknown `name`: a note "did you mean 'x'?" when a candidate is close,
/// else one listing the candidates after `heading` ("CHAIN 'bot.leg' has: "),
/// unless there are none.
void suggestOrList(Diagnostic& d, std::string_view name, const std::vector<std::string>& candidates,
                   const std::string& heading);

/// Formats a short list for notes: "'a', 'b' and 'c'" (at most `limit`, then "...").
std::string quotedList(const std::vector<std::string>& names, std::size_t limit = 12);

}  // namespace chitin
