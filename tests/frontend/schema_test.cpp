// The schema table: its shape, its phrases, and the generated reference manual.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "schema/feature_catalog.h"
#include "schema/schema.h"

namespace chitin {
namespace {

TEST(Schema, EveryKindIsDeclaredOnceWithKnownParents) {
  std::set<std::string> kinds;
  for (const schema::BlockSpec& b : schema::blocks()) {
    EXPECT_TRUE(kinds.insert(b.kind).second) << b.kind << " declared twice";
    EXPECT_FALSE(b.doc.empty()) << b.kind;
  }
  for (const schema::BlockSpec& b : schema::blocks()) {
    EXPECT_FALSE(b.parents.empty()) << b.kind;
    for (const std::string& p : b.parents)
      if (!p.empty()) {
        EXPECT_TRUE(kinds.count(p)) << b.kind << " names unknown parent " << p;
      }
  }
  for (const char* k : {"ROBOT", "BODY", "CHAIN", "LINK", "CONTACT", "SENSOR", "ACTUATOR", "CONTROLLER", "INPUTVAR",
                        "OUTPUTVAR", "ENVIRONMENT", "GROUND", "OBSTACLE", "TERRAIN", "MATERIAL", "EXPERIMENT", "LOG",
                        "RECORD", "PERTURB", "PANEL"})
    EXPECT_NE(schema::findBlock(k), nullptr) << k;
  EXPECT_EQ(schema::findBlock("LEG"), nullptr);
}

TEST(Schema, PropertiesAndFeaturesAreUniqueAndDocumented) {
  for (const schema::BlockSpec& b : schema::blocks()) {
    std::set<std::string> names;
    for (const schema::PropertySpec& p : b.properties) {
      EXPECT_TRUE(names.insert(p.name).second) << b.kind << "." << p.name;
      EXPECT_FALSE(p.doc.empty()) << b.kind << "." << p.name;
      EXPECT_FALSE(p.required && p.default_value) << b.kind << "." << p.name << " is required and has a default";
      if (p.type.kind == schema::TypeKind::Enum && p.default_value) {
        const auto& values = p.type.enum_values;
        EXPECT_NE(std::find(values.begin(), values.end(), p.default_value->text()), values.end())
            << b.kind << "." << p.name;
      }
    }
    for (const schema::FeatureSpec& f : b.features) {
      EXPECT_TRUE(names.insert(f.name).second) << b.kind << "." << f.name << " clashes";
      EXPECT_FALSE(f.doc.empty()) << b.kind << "." << f.name;
    }
  }
}

TEST(Schema, SeedPaperVocabulary) {
  const schema::BlockSpec* link = schema::findBlock("LINK");
  ASSERT_NE(link, nullptr);
  for (const char* f : {"Joint_Angle", "Joint_Velocity", "Joint_Acceleration", "Joint_Torque", "Joint_GoalAngle",
                        "Joint_ReactionForce"})
    EXPECT_NE(link->feature(f), nullptr) << f;
  EXPECT_EQ(link->feature("Joint_Angle")->access, schema::Access::ReadOnly);
  EXPECT_EQ(link->feature("Joint_Torque")->access, schema::Access::Writable);
  const schema::PropertySpec* dh = link->property("dh");
  ASSERT_NE(dh, nullptr);
  ASSERT_EQ(dh->type.fields.size(), 4u);
  EXPECT_EQ(dh->type.fields[0].name, "alpha");
  EXPECT_EQ(dh->type.fields[1].name, "a");
  EXPECT_EQ(dh->type.fields[1].dim, Dimension::length1());
  EXPECT_TRUE(link->allowedIn("CHAIN"));
  EXPECT_TRUE(link->allowedIn("LINK"));
  EXPECT_FALSE(link->allowedIn(""));

  const schema::BlockSpec* input = schema::findBlock("INPUTVAR");
  ASSERT_NE(input, nullptr);
  for (const char* p : {"feature", "samplerate", "delay", "noisemodel", "noiseamplitude", "bias", "gain",
                        "resolution", "limits", "dropout", "lowpass"})
    EXPECT_NE(input->property(p), nullptr) << p;
  EXPECT_EQ(input->property("samplerate")->type.kind, schema::TypeKind::Period);
  EXPECT_EQ(schema::findBlock("CONTROLLER")->openness, schema::Openness::Open);
  EXPECT_EQ(input->openness, schema::Openness::Closed);
  EXPECT_TRUE(schema::findBlock("PANEL")->entries);
}

TEST(Schema, Phrases) {
  EXPECT_EQ(schema::dimensionPhrase(Dimension::time1()), "a time (s)");
  EXPECT_EQ(schema::dimensionPhrase(Dimension::length1()), "a length (m)");
  EXPECT_EQ(schema::dimensionUnit(Dimension::mass1()), "kg");
  const schema::BlockSpec* chain = schema::findBlock("CHAIN");
  EXPECT_EQ(schema::typePhrase(chain->property("attach")->type), "a 3-vector of length (m)");
  EXPECT_EQ(schema::placementPhrase(*schema::findBlock("LINK")), "must be inside CHAIN or LINK");
  EXPECT_EQ(schema::placementPhrase(*schema::findBlock("ROBOT")), "must be at the top level of a file");
  EXPECT_EQ(schema::typePhrase(schema::findBlock("INPUTVAR")->property("noisemodel")->type),
            "one of 'none', 'uniform' or 'gaussian'");
}

TEST(FeatureCatalog, DefaultCatalogFollowsTheTable) {
  const FeatureCatalog& c = defaultFeatureCatalog();
  ASSERT_NE(c.find("LINK", "Joint_Angle"), nullptr);
  EXPECT_EQ(c.find("LINK", "Body_Position"), nullptr);
  EXPECT_EQ(c.find("NOSUCHKIND", "Joint_Angle"), nullptr);
  EXPECT_EQ(c.featuresOf("BODY").size(), schema::findBlock("BODY")->features.size());
  EXPECT_TRUE(c.featuresOf("CHAIN").empty());
}

TEST(FeatureCatalog, ACustomCatalogCanAddFeatures) {
  struct Extra : SchemaFeatureCatalog {
    schema::FeatureSpec strain{"Sensor_Strain", schema::FeatureType::Scalar, {}, schema::Access::ReadOnly, "strain"};
    std::vector<const schema::FeatureSpec*> featuresOf(std::string_view kind) const override {
      auto out = SchemaFeatureCatalog::featuresOf(kind);
      if (kind == "SENSOR") out.push_back(&strain);
      return out;
    }
    const schema::FeatureSpec* find(std::string_view kind, std::string_view name) const override {
      return FeatureCatalog::find(kind, name);  // the generic search over featuresOf
    }
  } extra;
  EXPECT_NE(extra.find("SENSOR", "Sensor_Strain"), nullptr);
  EXPECT_NE(extra.find("SENSOR", "Sensor_Value"), nullptr);
}

TEST(LanguageReference, CommittedFileMatchesTheTable) {
  const std::string path = std::string(CHITIN_EXAMPLES_DIR) + "/../docs/language-reference.md";
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << "missing " << path;
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_TRUE(text.str() == schema::referenceMarkdown())
      << "docs/language-reference.md is out of date with compiler/schema/schema.cpp; regenerate it:\n"
         "  build/chitin dump --schema-markdown > docs/language-reference.md";
}

}  // namespace
}  // namespace chitin
