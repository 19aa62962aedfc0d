// check_schema: kinds, placement, properties, types, dimensions, enums, defaults.
#include <gtest/gtest.h>

#include "frontend_test_support.h"
#include "passes/check_schema.h"

namespace chitin {
namespace {

using namespace chitin::testing;

// A robot that checks cleanly, with room for one more statement in the link.
std::string robotWith(const std::string& in_link, const std::string& in_robot = "") {
  return "ROBOT bot {\n"
         "  BODY base { mass = 1 kg; box = (10 cm, 10 cm, 2 cm); }\n"
         "  CHAIN leg {\n"
         "    LINK knee { dh = (0, 0, 0, 0); mass = 20 g; " + in_link + " }\n"
         "  }\n" + in_robot +
         "}\n";
}

const Diagnostic& only(const FrontEndRun& run) {
  EXPECT_EQ(run.diags->errorCount(), 1u) << run.rendered();
  static Diagnostic none;
  return run.diags->diagnostics().empty() ? none : run.diags->diagnostics()[0];
}

TEST(CheckSchema, CleanRobot) {
  auto run = runText(robotWith(""));
  EXPECT_TRUE(run.clean()) << run.rendered();
}

TEST(CheckSchema, UnknownBlockKindSuggestsAKind) {
  auto run = runText(robotWith("", "  SENSR s { class = \"X\"; }\n"));
  const Diagnostic& d = only(run);
  EXPECT_EQ(d.message, "unknown block kind 'SENSR'");
  EXPECT_EQ(d.range.line, 6u);
  EXPECT_EQ(d.range.col, 3u);
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_EQ(d.notes[0].message, "did you mean 'SENSOR'?");
}

TEST(CheckSchema, TemplateUsedAsBlockKind) {
  auto run = runText("TEMPLATE LEG(x) { attach = (x, 0, 0); }\n"
                     "ROBOT bot { BODY b { mass = 1; } LEG lf { } }\n");
  const Diagnostic& d = only(run);
  EXPECT_EQ(d.message, "unknown block kind 'LEG'");
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_EQ(d.notes[0].message, "'LEG' is a template: instantiate it as `LEG lf(...);`");
}

TEST(CheckSchema, BlockKindNotAllowedHere) {
  auto run = runText("ROBOT bot { BODY b { mass = 1; } LINK x { dh = (0, 0, 0, 0); mass = 1; } }\n");
  EXPECT_EQ(only(run).message, "LINK must be inside CHAIN or LINK, not inside ROBOT");
  auto top = runText("BODY b { mass = 1; }\n");
  EXPECT_EQ(only(top).message, "BODY must be inside ROBOT, not at the top level");
}

TEST(CheckSchema, UnknownPropertyWithSuggestion) {
  auto run = runText(robotWith("lenght = 3 cm;"));
  const Diagnostic& d = only(run);
  EXPECT_EQ(d.message, "unknown property 'lenght' in LINK 'knee'");
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_EQ(d.notes[0].message, "did you mean 'length'?");
}

TEST(CheckSchema, OpenBlocksTakeNumericParameters) {
  auto ok = runText("CONTROLLER c { class = \"PD\"; kp = 2.0; gains = (1, 2, 3); stride = 25 deg; }\n");
  EXPECT_TRUE(ok.clean()) << ok.rendered();
  const Object* c = ok.result->names.find("c");
  ASSERT_NE(c, nullptr);
  ASSERT_NE(c->property("kp"), nullptr);
  EXPECT_TRUE(c->property("kp")->parameter);
  EXPECT_FALSE(c->property("class")->parameter);

  auto typo = runText("CONTROLLER c { class = \"PD\"; samplrate = 1 ms; }\n");
  const Diagnostic& d = only(typo);
  EXPECT_EQ(d.message, "unknown property 'samplrate' in CONTROLLER 'c'");
  EXPECT_EQ(d.notes.at(0).message, "did you mean 'samplerate'?");

  auto text = runText("CONTROLLER c { class = \"PD\"; file = \"gait.csv\"; }\n");
  EXPECT_FALSE(text.diags->hasErrors());  // a file parameter: the class decides (model compiler)
  auto flag = runText("CONTROLLER c { class = \"PD\"; mode = true; }\n");
  EXPECT_EQ(only(flag).message,
            "parameter 'mode' of CONTROLLER 'c' must be a number, a name or a string (a file name), got a boolean");
  // A bare name is kept as a name for the class to check (`pattern = trot;`).
  auto name = runText("CONTROLLER c { class = \"PD\"; pattern = trot; }\n");
  ASSERT_FALSE(name.diags->hasErrors());
  const Value& chosen = name.result->names.find("c")->property("pattern")->value();
  EXPECT_EQ(chosen.kind, Value::Kind::Symbol);
  EXPECT_EQ(chosen.text(), "trot");
}

TEST(CheckSchema, WrongType) {
  auto run = runText("ROBOT bot { BODY b { mass = 1; } CHAIN leg { attach = \"here\"; } }\n");
  EXPECT_EQ(only(run).message, "'attach' expects a 3-vector of length (m), got a string");
  auto pair = runText("ROBOT bot { BODY b { mass = 1; } CHAIN leg { attach = (1, 2); } }\n");
  EXPECT_EQ(only(pair).message, "'attach' expects a 3-vector of length (m), got a 2-tuple");
  auto cls = runText("CONTROLLER c { class = SimplePD; }\n");
  EXPECT_EQ(only(cls).message, "'class' expects a string, got the name 'SimplePD'");
}

TEST(CheckSchema, WrongDimension) {
  auto run = runText("CONTROLLER c { class = \"PD\"; INPUTVAR i { feature = c.kp; delay = 3 cm; } kp = 1; }\n");
  EXPECT_EQ(only(run).message, "'delay' expects a time (s), got a length (m)");
  auto deg = runText("CONTROLLER c { class = \"PD\"; INPUTVAR i { feature = c.kp; delay = 30 deg; } kp = 1; }\n");
  EXPECT_EQ(only(deg).message, "'delay' expects a time (s), got a plain number or an angle (1)");
  auto element = runText(robotWith("com = (1 cm, 2 kg, 0);"));
  EXPECT_EQ(only(element).message, "element 2 of 'com' expects a length (m), got a mass (kg)");
}

TEST(CheckSchema, BareNumbersAreSI) {
  auto run = runText(robotWith("length = 0.08;"));
  ASSERT_TRUE(run.clean()) << run.rendered();
  const PropertySlot* length = run.result->names.find("bot.leg.knee")->property("length");
  EXPECT_EQ(length->value().dimension, Dimension::length1());
  EXPECT_DOUBLE_EQ(length->value().number, 0.08);
}

TEST(CheckSchema, PeriodsAcceptFrequencies) {
  auto run = runText("CONTROLLER c { class = \"PD\"; samplerate = 500 Hz; }\n");
  ASSERT_TRUE(run.clean()) << run.rendered();
  const Value& v = run.result->names.find("c")->property("samplerate")->value();
  EXPECT_DOUBLE_EQ(v.number, 0.002);
  EXPECT_EQ(v.dimension, Dimension::time1());
  auto bad = runText("CONTROLLER c { class = \"PD\"; samplerate = 2 kg; }\n");
  EXPECT_EQ(only(bad).message, "'samplerate' expects a time (s) or a frequency (Hz), got a mass (kg)");
}

TEST(CheckSchema, MissingRequiredProperty) {
  auto run = runText("CONTROLLER c { samplerate = 1 ms; }\n");
  const Diagnostic& d = only(run);
  EXPECT_EQ(d.message, "CONTROLLER 'c' is missing required property 'class'");
  EXPECT_EQ(d.range.col, 12u);
}

TEST(CheckSchema, EnumValuesBecomeSymbols) {
  auto run = runText(
      "CONTROLLER c { class = \"PD\"; kp = 1; INPUTVAR i { feature = c.kp; noisemodel = gaussian; } }\n");
  ASSERT_TRUE(run.clean()) << run.rendered();
  const Value& v = run.result->names.find("c.i")->property("noisemodel")->value();
  EXPECT_EQ(v.kind, Value::Kind::Symbol);
  EXPECT_EQ(v.text(), "gaussian");
}

TEST(CheckSchema, BadEnumValue) {
  auto run = runText(
      "CONTROLLER c { class = \"PD\"; kp = 1; INPUTVAR i { feature = c.kp; noisemodel = unifrom; } }\n");
  const Diagnostic& d = only(run);
  EXPECT_EQ(d.message, "unknown value 'unifrom' for 'noisemodel'");
  ASSERT_EQ(d.notes.size(), 2u);
  EXPECT_EQ(d.notes[0].message, "did you mean 'uniform'?");
  EXPECT_EQ(d.notes[1].message, "allowed values: 'none', 'uniform' and 'gaussian'");
  auto quoted = runText("EXPERIMENT e { duration = 1 s; integrator = \"rk4\"; }\n");
  EXPECT_EQ(only(quoted).notes.at(0).message, "write it without quotes: rk4");
}

TEST(CheckSchema, DefaultsAreFilledIn) {
  auto run = runText(robotWith(""));
  ASSERT_TRUE(run.clean()) << run.rendered();
  const Object* knee = run.result->names.find("bot.leg.knee");
  const PropertySlot* joint = knee->property("joint");
  ASSERT_NE(joint, nullptr);
  EXPECT_TRUE(joint->defaulted);
  EXPECT_EQ(joint->value().text(), "revolute");
  EXPECT_EQ(knee->property("limits"), nullptr);  // optional, no default
  // CHAIN parent: the robot's first BODY.
  const PropertySlot* parent = run.result->names.find("bot.leg")->property("parent");
  ASSERT_NE(parent, nullptr);
  EXPECT_TRUE(parent->defaulted);
  auto targets = run.result->names.resolutionsOf(parent->stmt);
  ASSERT_EQ(targets.size(), 1u);
  EXPECT_EQ(targets[0]->targets.at(0).object->path, "bot.base");
  // Every property of the schema with a default is present.
  for (const auto& p : schema::findBlock("LINK")->properties)
    if (p.default_value) {
      EXPECT_NE(knee->property(p.name), nullptr) << p.name;
    }
}

TEST(CheckSchema, ChainWithoutBody) {
  auto run = runText("ROBOT bot { CHAIN leg { LINK a { dh = (0, 0, 0, 0); mass = 1; } } }\n");
  EXPECT_EQ(only(run).message, "CHAIN 'leg' has no parent: ROBOT 'bot' declares no BODY");
}

TEST(CheckSchema, NamedTuples) {
  auto named = runText(robotWith("").replace(robotWith("").find("dh = (0, 0, 0, 0)"), 17,
                                             "dh = (theta = 90 deg, d = 1 cm, a = 2 cm, alpha = 0)"));
  ASSERT_TRUE(named.clean()) << named.rendered();
  const Value& dh = named.result->names.find("bot.leg.knee")->property("dh")->value();
  EXPECT_EQ(dh.names(), (std::vector<std::string>{"alpha", "a", "d", "theta"}));
  EXPECT_DOUBLE_EQ(dh.elements[1].number, 0.02);

  auto typo = runText(robotWith("inertia = (ixx = 1, iyy = 1, izz = 1, ixy = 0, ixz = 0, iyzx = 0);"));
  const Diagnostic& d = only(typo);
  EXPECT_EQ(d.message, "unknown field 'iyzx' in 'inertia'");
  EXPECT_EQ(d.notes.at(0).message, "did you mean 'iyz'?");

  auto missing = runText(robotWith("inertia = (ixx = 1, iyy = 1, izz = 1);"));
  EXPECT_EQ(only(missing).message, "'inertia' is missing fields 'ixy', 'ixz' and 'iyz'");
}

TEST(CheckSchema, RotationsAndRanges) {
  auto ok = runText("ROBOT bot { BODY b { mass = 1; orientation = (1, 0, 0, 0); } "
                    "CHAIN leg { orient = rpy(0, 0, 90 deg); "
                    "LINK a { dh = (0, 0, 0, 0); mass = 1; limits = (-60 deg, 60 deg); } } }\n");
  EXPECT_TRUE(ok.clean()) << ok.rendered();
  auto plain = runText("ROBOT bot { BODY b { mass = 1; } CHAIN leg { orient = (0, 0, 1); } }\n");
  const Diagnostic& d = only(plain);
  EXPECT_NE(d.message.find("'orient' expects a rotation"), std::string::npos) << d.message;
  EXPECT_EQ(d.notes.at(0).message, "write rpy(roll, pitch, yaw) to give the three angles");
  auto reversed = runText(robotWith("limits = (1, -1);"));
  EXPECT_EQ(only(reversed).message, "the lower bound of 'limits' is above its upper bound");
}

TEST(CheckSchema, PrismaticJointsTakeLengths) {
  auto ok = runText(robotWith("joint = prismatic; limits = (0, 5 cm); initial = 1 cm;"));
  EXPECT_TRUE(ok.clean()) << ok.rendered();
  auto bad = runText(robotWith("limits = (0, 5 cm);"));
  EXPECT_EQ(only(bad).message, "the upper bound of 'limits' expects a plain number or an angle (1), got a length (m)");
}

TEST(CheckSchema, EntriesOnlyInPanels) {
  auto run = runText("EXPERIMENT e { duration = 1 s; e.duration; }\n");
  EXPECT_EQ(only(run).message, "a bare entry is not allowed in EXPERIMENT (only in PANEL)");
}

TEST(CheckSchema, HandBuiltAst) {
  HandBuilt h;
  h.ast.statements.push_back(block("EXPERIMENT", "e", {prop("duration", num(2, Dimension::time1()), 2),
                                                       prop("integrator", ref("euler"), 3)},
                                   1));
  bindNames(h.ast, h.names, h.diags);
  checkSchema(h.ast, h.names, h.diags);
  EXPECT_FALSE(h.diags.hasErrors());
  const Object* e = h.names.find("e");
  EXPECT_EQ(e->spec, schema::findBlock("EXPERIMENT"));
  EXPECT_EQ(e->property("integrator")->value().kind, Value::Kind::Symbol);
  EXPECT_TRUE(e->property("timestep")->defaulted);
  EXPECT_DOUBLE_EQ(e->property("timestep")->value().number, 1e-4);
}

TEST(CheckSchema, DiagnosticsInTemplateInstancesCarryNotes) {
  auto run = runText("TEMPLATE LEG(m) { LINK a { dh = (0, 0, 0, 0); mass = m; lenght = 1; } }\n"
                     "ROBOT bot { BODY b { mass = 1; }\n"
                     "  LEG lf(m = 1 kg);\n"
                     "}\n");
  const Diagnostic& d = only(run);
  EXPECT_EQ(d.message, "unknown property 'lenght' in LINK 'a'");
  EXPECT_EQ(d.range.line, 1u);
  ASSERT_EQ(d.notes.size(), 2u);
  EXPECT_EQ(d.notes[0].message, "in instantiation of template 'LEG' here");
  EXPECT_EQ(d.notes[0].range.line, 3u);
  EXPECT_EQ(d.notes[1].message, "did you mean 'length'?");
}

}  // namespace
}  // namespace chitin
