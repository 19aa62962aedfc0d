// The expand_includes pass on files under data/include/.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "ast/ast.h"
#include "diagnostics/diagnostics.h"
#include "parse/parse.h"
#include "passes/evaluate_constants.h"
#include "passes/expand_includes.h"
#include "passes/instantiate_templates.h"

namespace chitin {
namespace {

namespace fs = std::filesystem;

const std::string kDir = std::string(CHITIN_TEST_DATA_DIR) + "/include";

class Includes : public ::testing::Test {
protected:
  Includes() : diags(sources) {}

  /// Loads, parses and expands `path`; the AST is in `file`.
  void expand(const std::string& path, std::vector<std::string> include_paths = {}) {
    std::string error;
    FileId id = sources.load(path, &error);
    ASSERT_NE(id, kNoFile) << error;
    std::optional<ast::File> parsed = parseFile(id, sources, diags);
    ASSERT_TRUE(parsed) << rendered();
    file = std::move(*parsed);
    expandIncludes(file, sources, diags, include_paths);
  }
  std::string rendered() const {
    std::ostringstream out;
    diags.render(out, false);
    return out.str();
  }
  std::vector<std::string> constNames(const std::vector<ast::Statement>& body) const {
    std::vector<std::string> names;
    for (const ast::Statement& s : body) {
      if (s.kind == ast::Statement::Kind::Const) names.push_back(s.name);
    }
    return names;
  }
  const ast::Statement* findConst(const std::string& name) const {
    for (const ast::Statement& s : file.statements) {
      if (s.kind == ast::Statement::Kind::Const && s.name == name) return &s;
    }
    return nullptr;
  }

  SourceManager sources;
  DiagnosticEngine diags;
  ast::File file;
};

TEST_F(Includes, IncludeOnce) {
  expand(kDir + "/once_main.chitin");
  ASSERT_FALSE(diags.hasErrors()) << rendered();
  // shared.chitin appears once, where it was first included; the later includes vanish.
  ASSERT_EQ(file.statements.size(), 2u);
  EXPECT_EQ(file.statements[0].name, "SHARED");
  const ast::Statement& robot = file.statements[1];
  ASSERT_EQ(robot.body.size(), 2u);
  EXPECT_EQ(robot.body[0].keyword, "BODY");
  EXPECT_EQ(robot.body[1].name, "length");
  // The statements keep their own file's positions.
  EXPECT_EQ(sources.file(file.statements[0].range.file).path, kDir + "/shared.chitin");
  EXPECT_EQ(sources.file(robot.body[0].range.file).path, kDir + "/body.chitin");

  evaluateConstants(file, diags);
  ASSERT_FALSE(diags.hasErrors()) << rendered();
  EXPECT_DOUBLE_EQ(robot.body[1].evaluated->number, 0.02);
}

TEST_F(Includes, CycleNamesTheChain) {
  expand(kDir + "/cycle_a.chitin");
  ASSERT_EQ(diags.errorCount(), 1u) << rendered();
  const Diagnostic& d = diags.diagnostics()[0];
  EXPECT_EQ(d.message, "include cycle: cycle_a.chitin -> cycle_b.chitin -> cycle_a.chitin");
  EXPECT_EQ(sources.file(d.range.file).path, kDir + "/cycle_b.chitin");
  EXPECT_EQ(d.range.line, 1u);
  EXPECT_EQ(d.range.col, 9u);  // the file name
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_EQ(d.notes[0].message, "in file included from here");
  EXPECT_EQ(sources.file(d.notes[0].range.file).path, kDir + "/cycle_a.chitin");
  EXPECT_EQ(d.notes[0].range.line, 2u);
  // What could be included still is.
  EXPECT_EQ(constNames(file.statements), (std::vector<std::string>{"B", "A"}));
}

TEST_F(Includes, SelfInclude) {
  expand(kDir + "/self.chitin");
  ASSERT_EQ(diags.errorCount(), 1u);
  EXPECT_EQ(diags.diagnostics()[0].message, "include cycle: self.chitin -> self.chitin");
}

TEST_F(Includes, NotFound) {
  expand(kDir + "/missing.chitin", {kDir + "/lib1"});
  ASSERT_EQ(diags.errorCount(), 1u);
  const Diagnostic& d = diags.diagnostics()[0];
  EXPECT_EQ(d.message, "cannot find include file 'sahred.chitin'");
  ASSERT_EQ(d.notes.size(), 3u) << rendered();
  EXPECT_EQ(d.notes[0].message, "looked in '" + kDir + "'");
  EXPECT_EQ(d.notes[1].message, "looked in '" + kDir + "/lib1'");
  EXPECT_EQ(d.notes[2].message, "did you mean 'shared.chitin'?");
  std::string text = rendered();
  EXPECT_NE(text.find("missing.chitin:1:9: error: cannot find include file 'sahred.chitin'"),
            std::string::npos) << text;
}

TEST_F(Includes, SearchOrder) {
  // The includer's folder first (local.chitin), then the include paths in order.
  expand(kDir + "/search_main.chitin", {kDir + "/lib1", kDir + "/lib2"});
  ASSERT_FALSE(diags.hasErrors()) << rendered();
  ASSERT_NE(findConst("PARTS_FROM"), nullptr);
  EXPECT_EQ(findConst("PARTS_FROM")->value.text(), "lib1");
  EXPECT_EQ(findConst("LOCAL_FROM")->value.text(), "include");
  // sub/nested.chitin found sibling.chitin next to itself.
  EXPECT_NE(findConst("SIBLING"), nullptr);
}

TEST_F(Includes, SearchOrderReversed) {
  expand(kDir + "/search_main.chitin", {kDir + "/lib2", kDir + "/lib1"});
  ASSERT_FALSE(diags.hasErrors()) << rendered();
  EXPECT_EQ(findConst("PARTS_FROM")->value.text(), "lib2");
}

TEST_F(Includes, SyntaxErrorInIncludedFile) {
  expand(kDir + "/syntax_main.chitin");
  ASSERT_TRUE(diags.hasErrors());
  const Diagnostic& d = diags.diagnostics()[0];
  EXPECT_EQ(sources.file(d.range.file).path, kDir + "/broken.chitin");
  ASSERT_FALSE(d.notes.empty());
  EXPECT_EQ(d.notes.back().message, "in file included from here");
  EXPECT_TRUE(file.statements.empty());
}

TEST_F(Includes, InsideTemplateBodies) {
  expand(kDir + "/template_main.chitin");
  ASSERT_FALSE(diags.hasErrors()) << rendered();
  evaluateConstants(file, diags);
  instantiateTemplates(file, diags);
  ASSERT_FALSE(diags.hasErrors()) << rendered();
  ASSERT_EQ(file.statements.size(), 2u);
  const ast::Statement& leg = file.statements[1];
  EXPECT_EQ(leg.keyword, "CHAIN");
  ASSERT_EQ(leg.body.size(), 1u);
  EXPECT_DOUBLE_EQ(leg.body[0].body[0].evaluated->number, 0.04);
}

TEST_F(Includes, DepthLimit) {
  fs::path dir = fs::temp_directory_path() / ("chitin_include_depth_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const int n = kMaxIncludeDepth + 5;
  for (int i = 0; i < n; ++i) {
    std::ofstream out(dir / ("f" + std::to_string(i) + ".chitin"));
    out << "include \"f" << (i + 1) << ".chitin\";\n";
  }
  std::ofstream(dir / ("f" + std::to_string(n) + ".chitin")) << "const END = 1;\n";
  expand((dir / "f0.chitin").string());
  fs::remove_all(dir);
  ASSERT_EQ(diags.errorCount(), 1u);
  EXPECT_EQ(diags.diagnostics()[0].message, "includes nested deeper than 64 files");
}

// SourceManager::load (the main file and every include): only a regular file
// within the size limit is read; what it is is decided on the opened
// descriptor before any read, so /dev/zero, a FIFO or a directory fail at once.
TEST(SourceLoad, OnlyRegularFilesWithinTheLimitAreRead) {
  const fs::path dir = fs::temp_directory_path() / ("chitin_source_load_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string file = (dir / "ten.chitin").string();
  std::ofstream(file) << "0123456789";
  SourceManager sources;
  std::string error;
  const FileId id = sources.load(file, &error, 10);
  ASSERT_NE(id, kNoFile) << error;
  EXPECT_EQ(sources.file(id).text, "0123456789");
  EXPECT_EQ(sources.load(file, &error, 9), kNoFile);
  EXPECT_NE(error.find("is too large"), std::string::npos) << error;
  fs::create_symlink(file, dir / "link.chitin");  // a symlink to a regular file is fine
  EXPECT_NE(sources.load((dir / "link.chitin").string(), &error), kNoFile) << error;
  EXPECT_EQ(sources.load(dir.string(), &error), kNoFile);
  EXPECT_NE(error.find("is a directory"), std::string::npos) << error;
  EXPECT_EQ(sources.load("/dev/zero", &error), kNoFile);
  EXPECT_NE(error.find("is a character device"), std::string::npos) << error;
  const std::string fifo = (dir / "pipe.chitin").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(sources.load(fifo, &error), kNoFile);  // no writer: it would block if it waited
  EXPECT_NE(error.find("is a FIFO"), std::string::npos) << error;
  EXPECT_EQ(sources.load((dir / "missing.chitin").string(), &error), kNoFile);
  EXPECT_NE(error.find("No such file"), std::string::npos) << error;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace chitin
