// Which state features an object of a given kind has. resolve_references asks
// this interface (not the schema table directly), so a later catalog can add
// features that depend on more than the kind (a sensor class's outputs, a
// controller class's published variables) or typed accessors for the runtime.
#pragma once

#include <string_view>
#include <vector>

#include "schema/schema.h"

namespace chitin {

class FeatureCatalog {
public:
  virtual ~FeatureCatalog() = default;
  /// Every state feature of objects of `kind` (empty for unknown kinds).
  virtual std::vector<const schema::FeatureSpec*> featuresOf(std::string_view kind) const = 0;
  /// The feature `name` of `kind`, or nullptr.
  virtual const schema::FeatureSpec* find(std::string_view kind, std::string_view name) const;
};

/// The catalog backed by the schema table (schema::BlockSpec::features).
class SchemaFeatureCatalog : public FeatureCatalog {
public:
  std::vector<const schema::FeatureSpec*> featuresOf(std::string_view kind) const override;
  const schema::FeatureSpec* find(std::string_view kind, std::string_view name) const override;
};

/// A process-wide SchemaFeatureCatalog, the default for the pipeline.
const FeatureCatalog& defaultFeatureCatalog();

}  // namespace chitin
