// The whole front end: the seed paper's stub, includes and the stdlib, stops
// after errors, and every shipped example.
#include <gtest/gtest.h>

#include <filesystem>

#include "frontend_test_support.h"

namespace chitin {
namespace {

using namespace chitin::testing;
namespace fs = std::filesystem;

const std::string kSeed = std::string(CHITIN_TEST_DATA_DIR) + "/seed";

TEST(Pipeline, SeedPaperStubChecksCleanly) {
  auto run = runPath(kSeed + "/stub.chitin");
  ASSERT_TRUE(run.clean()) << run.rendered();
  const Object* angle = run.result->names.find("jointbrain.angle");
  ASSERT_NE(angle, nullptr);
  EXPECT_DOUBLE_EQ(angle->property("delay")->value().number, 0.004);
  EXPECT_EQ(angle->property("noisemodel")->value().text(), "uniform");
  EXPECT_DOUBLE_EQ(angle->property("samplerate")->value().number, 0.002);
  auto r = run.result->names.resolutionsOf(angle->property("feature")->stmt);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0]->targets.at(0).path(), "robot1.leg1.segment1.Joint_Angle");
  const Object* torque = run.result->names.find("jointbrain.torque");
  EXPECT_EQ(run.result->names.resolutionsOf(torque->property("feature")->stmt).at(0)->targets.at(0).feature,
            "Joint_Torque");
}

TEST(Pipeline, SeedPaperMisspellingIsCaught) {
  auto run = runPath(kSeed + "/stub_misspelt.chitin");
  ASSERT_EQ(run.diags->errorCount(), 1u) << run.rendered();
  const Diagnostic& d = run.diags->diagnostics()[0];
  EXPECT_EQ(d.message, "unknown property 'noiseamplitute' in INPUTVAR 'angle'");
  EXPECT_EQ(d.range.line, 12u);
  EXPECT_EQ(d.range.col, 5u);
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_EQ(d.notes[0].message, "did you mean 'noiseamplitude'?");
}

TEST(Pipeline, StopsAfterSyntaxErrors) {
  auto run = runText("ROBOT bot { BODY b { mass = 1 } }\n");
  EXPECT_TRUE(run.diags->hasErrors());
  EXPECT_EQ(run.result, nullptr);
}

TEST(Pipeline, StopsAfterEvaluationErrors) {
  // The include error must not be followed by "unknown name 'rubber'".
  auto run = runText("include \"no_such_file.chitin\";\n"
                     "ENVIRONMENT world { GROUND g { material = rubber; } }\n");
  ASSERT_EQ(run.diags->errorCount(), 1u) << run.rendered();
  ASSERT_NE(run.result, nullptr);
  EXPECT_EQ(run.result->reached, Stage::Parse);
}

TEST(Pipeline, StopsAfterDuplicateNames) {
  auto run = runText("ROBOT a { BODY b { mass = 1; } BODY b { mass = 1; } }\n");
  ASSERT_EQ(run.diags->errorCount(), 1u) << run.rendered();
  EXPECT_EQ(run.result->reached, Stage::Evaluate);
}

TEST(Pipeline, StandardLibraryIsOnTheIncludePath) {
  auto run = runText("include \"materials.chitin\";\n"
                     "ENVIRONMENT world { GROUND g { material = rubber; } }\n");
  EXPECT_TRUE(run.clean()) << run.rendered();
  FrontEndOptions elsewhere;
  elsewhere.stdlib_dir = kSeed;  // no materials.chitin there
  auto missing = runText("include \"materials.chitin\";\n", elsewhere);
  EXPECT_TRUE(missing.diags->hasErrors());
}

TEST(Pipeline, IncludePathsComeBeforeTheStdlib) {
  FrontEndOptions options;
  options.include_paths = {kSeed};
  auto run = runText("include \"robot1.chitin\";\n", options);
  EXPECT_TRUE(run.clean()) << run.rendered();
  ASSERT_NE(run.result->names.find("robot1.leg1.segment1"), nullptr);
}

TEST(Pipeline, StopAfterParse) {
  FrontEndOptions options;
  options.stop_after = Stage::Parse;
  auto run = runText("ROBOT bot { NONSENSE x { } }\n", options);
  EXPECT_FALSE(run.diags->hasErrors());
  ASSERT_NE(run.result, nullptr);
  EXPECT_TRUE(run.result->complete);
  EXPECT_TRUE(run.result->names.objects().empty());
}

TEST(Examples, EveryExampleChecksWithoutErrorsOrWarnings) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(CHITIN_EXAMPLES_DIR))
    if (entry.path().extension() == ".chitin") files.push_back(entry.path());
  for (const auto& entry : fs::directory_iterator(std::string(CHITIN_EXAMPLES_DIR) + "/../stdlib"))
    if (entry.path().extension() == ".chitin") files.push_back(entry.path());
  EXPECT_GE(files.size(), 5u);
  for (const fs::path& f : files) {
    auto run = runPath(f.string());
    EXPECT_TRUE(run.clean()) << f << "\n" << run.rendered();
  }
}

}  // namespace
}  // namespace chitin
