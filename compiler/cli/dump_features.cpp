#include "cli/dump_features.h"

#include <algorithm>
#include <iomanip>
#include <ostream>

#include "model/feature_registry.h"
#include "support/json.h"

namespace chitin::cli {
namespace {

std::string accessText(const model::FeatureEntry& e) {
  std::string s = model::accessName(e.access);
  if (e.access == model::Access::Parameter && e.runtime) s += " (live)";
  return s;
}

}  // namespace

void printFeatures(std::ostream& out, const CheckedDescription& description, bool json) {
  const model::FeatureRegistry registry =
      model::buildFeatureRegistry(description.names, sim::ClassRegistry::builtin());
  if (json) {
    out << "[\n";
    const auto& entries = registry.entries();
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const auto& e = entries[i];
      out << "  {\"path\": " << jsonString(e.path) << ", \"type\": " << jsonString(e.type)
          << ", \"unit\": " << jsonString(e.unit) << ", \"access\": " << jsonString(model::accessName(e.access))
          << ", \"live\": " << (e.runtime ? "true" : "false") << "}" << (i + 1 < entries.size() ? "," : "") << "\n";
    }
    out << "]\n";
    return;
  }
  std::size_t path_w = 4, type_w = 4, unit_w = 4;
  for (const auto& e : registry.entries()) {
    path_w = std::max(path_w, e.path.size());
    type_w = std::max(type_w, e.type.size());
    unit_w = std::max(unit_w, e.unit.size());
  }
  out << std::left << std::setw(static_cast<int>(path_w)) << "PATH" << "  " << std::setw(static_cast<int>(type_w))
      << "TYPE" << "  " << std::setw(static_cast<int>(unit_w)) << "UNIT" << "  ACCESS\n";
  for (const auto& e : registry.entries()) {
    out << std::left << std::setw(static_cast<int>(path_w)) << e.path << "  " << std::setw(static_cast<int>(type_w))
        << e.type << "  " << std::setw(static_cast<int>(unit_w)) << (e.unit.empty() ? "-" : e.unit) << "  "
        << accessText(e) << "\n";
  }
}

}  // namespace chitin::cli
