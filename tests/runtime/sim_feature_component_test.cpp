// Components of vector features (sim::selectComponent): an element reads and
// points where the whole vector's element lives, a norm is computed and has
// no storage, names that are no component are refused; and a log of a
// component writes the same numbers as the whole vector's column.
#include <cmath>

#include <gtest/gtest.h>

#include "chitin/sim/simulation.h"
#include "test_models.h"

namespace chitin::sim {
namespace {

FeatureRef contactForce(const Model& model) {
  auto ref = resolveModelFeature(model, ObjectKind::Contact, 0, "Contact_Force");
  EXPECT_TRUE(ref.has_value());
  return ref.value_or(FeatureRef{});
}

TEST(FeatureComponent, ElementAndNormOfAContactForce) {
  const Model model = testing_support::freeBox(1.0, Vec3(0, 0, -9.81), true, 0.0597548);  // near rest on its four feet
  Simulation sim(model, SimulationSpec{});
  for (int k = 0; k < 50; ++k) sim.tick();
  const FeatureRef whole = contactForce(model);
  Vec3 force;
  sim.read(whole, force.data());
  ASSERT_GT(force.z(), 0);  // the box stands on its feet

  const std::optional<FeatureRef> z = selectComponent(whole, "z");
  ASSERT_TRUE(z);
  EXPECT_EQ(z->type, FeatureType::Scalar);
  EXPECT_EQ(z->width(), 1);
  double value = 0;
  sim.read(*z, &value);
  EXPECT_EQ(value, force.z());
  // Plain storage: the same address as the whole vector's element.
  EXPECT_EQ(featureElement(model, sim.data(), sim.state(), *z, 0),
            featureElement(model, sim.data(), sim.state(), whole, 2));
  EXPECT_EQ(wholeValue(*z).type, FeatureType::Vec3);

  const std::optional<FeatureRef> norm = selectComponent(whole, "norm");
  ASSERT_TRUE(norm);
  sim.read(*norm, &value);
  EXPECT_DOUBLE_EQ(value, force.norm());
  EXPECT_EQ(featureElement(model, sim.data(), sim.state(), *norm, 0), nullptr);  // computed
  EXPECT_FALSE(norm->writable());

  EXPECT_FALSE(selectComponent(whole, "w"));
  EXPECT_FALSE(selectComponent(*z, "x"));  // a component has none
  auto active = resolveModelFeature(model, ObjectKind::Contact, 0, "Contact_Active");
  ASSERT_TRUE(active);
  EXPECT_FALSE(selectComponent(*active, "x"));
  EXPECT_EQ(componentNames(FeatureType::Quaternion), (std::vector<std::string>{"w", "x", "y", "z"}));
}

TEST(FeatureComponent, QuaternionElement) {
  const Model model = testing_support::freeBox(1.0, Vec3(0, 0, -9.81), false, 1.0);
  Simulation sim(model, SimulationSpec{});
  auto whole = resolveModelFeature(model, ObjectKind::Body, 0, "Body_Orientation");
  ASSERT_TRUE(whole);
  auto w = selectComponent(*whole, "w");
  ASSERT_TRUE(w);
  double value = 0;
  sim.read(*w, &value);
  EXPECT_EQ(value, 1.0);
  EXPECT_FALSE(selectComponent(*whole, "norm"));
}

}  // namespace
}  // namespace chitin::sim
