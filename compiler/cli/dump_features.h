// `chitin dump --features FILE`: every dotted path of a description (state
// features, inputs and parameters) with its type, unit and access.
#pragma once

#include <iosfwd>

#include "passes/pipeline.h"

namespace chitin::cli {

/// Prints the feature registry of a checked description, one path per line.
void printFeatures(std::ostream& out, const CheckedDescription& description, bool json);

}  // namespace chitin::cli
