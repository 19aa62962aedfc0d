// Readable and JSON renderings of a checked description, for `check --summary`
// and `dump --resolved`.
#pragma once

#include <iosfwd>
#include <string>

#include "passes/pipeline.h"

namespace chitin::cli {

/// What a file declares: one line per top-level object with counts of what it
/// contains, then the totals.
void printSummary(std::ostream& out, const std::string& file, const CheckedDescription& d);

/// The namespace tree with every property (defaults marked) and what each
/// reference resolved to.
void printResolved(std::ostream& out, const CheckedDescription& d);
void printResolvedJson(std::ostream& out, const CheckedDescription& d, const SourceManager& sources);

}  // namespace chitin::cli
