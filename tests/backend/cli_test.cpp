// The commands' user errors and summaries: run --backend, emit, build.
#include "backend_test_support.h"

namespace chitin::backend::test {
namespace {

std::string pendulum() { return examplesDir() + "/pendulum/pendulum.chitin"; }

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(RunBackend, DefaultIsTheJitAndTheSummarySaysSo) {
  const std::string out = freshDir("run_jit");
  Result r = chitin({"run", pendulum(), "--duration", "0.1", "--out", out});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "backend    jit, ")) << r.output;
  // The second run of the same experiment loads the object from the cache.
  r = chitin({"run", pendulum(), "--duration", "0.1", "--out", out, "--force"});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "(cached)")) << r.output;
  r = chitin({"run", pendulum(), "--duration", "0.1", "--out", out, "--force", "--backend=interp"});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "backend    interp")) << r.output;
}

TEST(RunBackend, UnknownBackendListsTheChoices) {
  Result r = chitin({"run", pendulum(), "--duration", "0.1", "--backend=llvm"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.output, "chitin: error: unknown backend 'llvm'")) << r.output;
  EXPECT_TRUE(contains(r.output, "--backend=jit")) << r.output;
  EXPECT_TRUE(contains(r.output, "--backend=interp")) << r.output;
}

TEST(Emit, PrintsTheGeneratedTranslationUnit) {
  Result r = chitin({"emit", pendulum()});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "chitin_generated_dynamics")) << r.output.substr(0, 2000);
  EXPECT_TRUE(contains(r.output, "chitin_generated_check"));
  const std::string dir = freshDir("emit");
  r = chitin({"emit", pendulum(), "-o", dir + "/p.cpp"});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir + "/p.cpp"));
  r = chitin({"emit", pendulum(), "-o", dir + "/p.cpp"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.output, "exists")) << r.output;
}

TEST(Tunable, WrongPathIsAnErrorWithASuggestion) {
  Result r = chitin({"emit", pendulum(), "--tunable", "pendulum.arm.rod.mas"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.output, "<command line>:1:1: error:")) << r.output;
  EXPECT_TRUE(contains(r.output, "did you mean 'mass'?")) << r.output;
  const std::string dir = freshDir("bad_tunable");
  r = chitin({"build", pendulum(), "-o", dir + "/p", "--tunable", "pendulm.arm.rod.mass"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.output, "did you mean 'pendulum'?")) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/p"));
  // A parameter that is not folded (the initial angle) is accepted as it is.
  r = chitin({"emit", pendulum(), "--tunable", "pendulum.arm.rod.initial"});
  EXPECT_EQ(r.status, 0) << r.output.substr(0, 2000);
}

TEST(Tunable, WrongPathInTheExperimentIsAnErrorAtItsLine) {
  const std::string dir = freshDir("bad_tunable_property");
  std::ifstream in(pendulum());
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  text.replace(text.find("duration = 5 s;"), 15, "duration = 5 s; tunable = pendulum.arm.rod.mas;");
  std::ofstream(dir + "/p.chitin") << text;
  Result r = chitin({"emit", dir + "/p.chitin"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.output, "p.chitin:26:")) << r.output;
  EXPECT_TRUE(contains(r.output, "did you mean 'mass'?")) << r.output;
}

TEST(Build, UnwritableOutputFolderIsAClearError) {
  const std::string dir = freshDir("unwritable");
  std::ofstream(dir + "/file") << "not a folder\n";
  Result r = chitin({"build", pendulum(), "-o", dir + "/file/exe"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.output, "chitin: error: cannot write the executable")) << r.output;
  EXPECT_TRUE(contains(r.output, "is not a folder")) << r.output;
  r = chitin({"build", pendulum(), "-o", dir + "/missing/exe"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.output, "does not exist")) << r.output;
}

TEST(Build, MissingCompilerIsAClearError) {
  const std::string dir = freshDir("no_compiler");
  fs::create_directories(dir + "/empty bin");
  Result r = chitin({"build", pendulum(), "-o", dir + "/p"}, {"PATH=" + dir + "/empty bin"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.output, "chitin: error: no C++ compiler on PATH")) << r.output;
  EXPECT_TRUE(contains(r.output, "p.chitin-build")) << r.output;  // where the sources are
  EXPECT_FALSE(fs::exists(dir + "/p"));
}

TEST(Build, RefusesToReplaceAFileItDidNotWrite) {
  const std::string dir = freshDir("replace");
  std::ofstream(dir + "/mine") << "my notes\n";
  Result r = chitin({"build", pendulum(), "-o", dir + "/mine"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.output, "was not written by `chitin build`")) << r.output;
  std::ifstream in(dir + "/mine");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "my notes");
  // Its own output it replaces; and it prints the time the build took.
  r = chitin({"build", pendulum(), "-o", dir + "/p"});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "chitin build: ")) << r.output;
  EXPECT_TRUE(contains(r.output, " s\n")) << r.output;
  r = chitin({"build", pendulum(), "-o", dir + "/p"});
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/p.chitin-build"));
  // Nor does it write into (or remove) a folder of the user's that has the build folder's name.
  fs::create_directories(dir + "/q.chitin-build");
  std::ofstream(dir + "/q.chitin-build/notes.txt") << "mine\n";
  r = chitin({"build", pendulum(), "-o", dir + "/q"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.output, "was not made by `chitin build`")) << r.output;
  EXPECT_TRUE(fs::exists(dir + "/q.chitin-build/notes.txt"));
}

TEST(Build, CompilerFailureKeepsTheSources) {
  // A compiler that always fails, first on PATH.
  const std::string dir = freshDir("bad_compiler");
  fs::create_directories(dir + "/bin");
  {
    std::ofstream script(dir + "/bin/c++");
    script << "#!/bin/sh\necho 'fake compiler: no thanks' >&2\nexit 3\n";
  }
  fs::permissions(dir + "/bin/c++", fs::perms::owner_all);
  Result r = chitin({"build", pendulum(), "-o", dir + "/p"}, {"PATH=" + dir + "/bin"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.output, "fake compiler: no thanks")) << r.output;
  EXPECT_TRUE(contains(r.output, "the C++ compiler failed")) << r.output;
  EXPECT_TRUE(fs::exists(dir + "/p.chitin-build/dynamics.cpp")) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/p"));
}

}  // namespace
}  // namespace chitin::backend::test
