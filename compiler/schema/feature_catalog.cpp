#include "schema/feature_catalog.h"

namespace chitin {

const schema::FeatureSpec* FeatureCatalog::find(std::string_view kind, std::string_view name) const {
  for (const schema::FeatureSpec* f : featuresOf(kind))
    if (f->name == name) return f;
  return nullptr;
}

std::vector<const schema::FeatureSpec*> SchemaFeatureCatalog::featuresOf(std::string_view kind) const {
  std::vector<const schema::FeatureSpec*> out;
  if (const schema::BlockSpec* b = schema::findBlock(kind))
    for (const schema::FeatureSpec& f : b->features) out.push_back(&f);
  return out;
}

const schema::FeatureSpec* SchemaFeatureCatalog::find(std::string_view kind, std::string_view name) const {
  const schema::BlockSpec* b = schema::findBlock(kind);
  return b ? b->feature(name) : nullptr;
}

const FeatureCatalog& defaultFeatureCatalog() {
  static const SchemaFeatureCatalog catalog;
  return catalog;
}

}  // namespace chitin
