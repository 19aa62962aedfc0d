// The named material table: lookup, and sanity of every entry.
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "chitin/contact/material.h"

namespace chitin::contact {
namespace {

TEST(ContactMaterial, FindsNamedMaterials) {
  for (const char* name : {"rubber", "wood", "steel", "soil", "sand", "ice", "glass_adhesive"})
    EXPECT_TRUE(findMaterial(name).has_value()) << name;
  EXPECT_FALSE(findMaterial("Rubber").has_value());  // names are exact, lower case
  EXPECT_FALSE(findMaterial("unobtainium").has_value());
}

TEST(ContactMaterial, TableEntriesArePlausible) {
  std::set<std::string> names;
  for (const NamedMaterial& entry : namedMaterials()) {
    const Material& m = entry.material;
    EXPECT_TRUE(names.insert(std::string(entry.name)).second) << "duplicate " << entry.name;
    EXPECT_FALSE(entry.description.empty()) << entry.name;
    EXPECT_GT(m.stiffness, 0.0) << entry.name;
    EXPECT_GE(m.damping, 0.0) << entry.name;
    EXPECT_GT(m.mu_dynamic, 0.0) << entry.name;
    EXPECT_LE(m.mu_dynamic, m.mu_static) << entry.name;
    EXPECT_GE(m.adhesion, 0.0) << entry.name;
    EXPECT_GT(m.tangential_stiffness, 0.0) << entry.name;
    EXPECT_GE(m.tangential_damping, 0.0) << entry.name;
  }
  EXPECT_EQ(names.size(), 7u);
}

TEST(ContactMaterial, DistinctSurfaces) {
  // Ice is the slipperiest, rubber grips; only the adhesive pad pulls.
  EXPECT_LT(findMaterial("ice")->mu_static, findMaterial("wood")->mu_static);
  EXPECT_GT(findMaterial("rubber")->mu_static, findMaterial("steel")->mu_static);
  EXPECT_EQ(findMaterial("rubber")->model, NormalModel::HuntCrossley);
  EXPECT_GT(findMaterial("glass_adhesive")->adhesion, 0.0);
  EXPECT_EQ(findMaterial("steel")->adhesion, 0.0);
}

TEST(ContactMaterial, CastsToOtherScalars) {
  const auto wood = findMaterial<float>("wood");
  ASSERT_TRUE(wood.has_value());
  EXPECT_FLOAT_EQ(wood->stiffness, static_cast<float>(findMaterial("wood")->stiffness));
  EXPECT_EQ(wood->model, NormalModel::Linear);
}

}  // namespace
}  // namespace chitin::contact
