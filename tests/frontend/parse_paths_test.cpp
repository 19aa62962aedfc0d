// The parser builds a file's AST in two ways (parse/parse_check.h): from the
// parser's rule events without a parse tree, normally, and from a complete
// parse tree when it has to report errors. Both must give the same AST, to the
// last source position.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "parse/parse_check.h"

namespace chitin {
namespace {

using parse_detail::ParsePath;

void expectSameAst(const std::string& text, const std::string& name = "test.chitin") {
  SourceManager sources;
  DiagnosticEngine streaming_diags(sources), tree_diags(sources);
  FileId file = sources.add(name, text);
  auto streamed = parse_detail::parseFileVia(ParsePath::Streaming, file, sources, streaming_diags);
  auto split = parse_detail::parseFileVia(ParsePath::Split, file, sources, streaming_diags);
  auto tree = parse_detail::parseFileVia(ParsePath::Tree, file, sources, tree_diags);
  EXPECT_FALSE(streaming_diags.hasErrors()) << name;
  ASSERT_TRUE(tree.has_value()) << name;
  ASSERT_TRUE(streamed.has_value()) << name;
  ASSERT_TRUE(split.has_value()) << name;
  EXPECT_EQ(ast::dumpText(*streamed), ast::dumpText(*tree)) << name;
  EXPECT_EQ(ast::dumpJson(*streamed, sources), ast::dumpJson(*tree, sources)) << name;
  EXPECT_EQ(ast::dumpJson(*split, sources), ast::dumpJson(*tree, sources)) << name;
}

TEST(ParsePaths, AgreeOnEveryConstruct) {
  const char* cases[] = {
      "",
      ";;",
      "x = 1;",
      "include \"a/b.chitin\";",
      "const G = 9.81 m/s^2;",
      "ROBOT r { mass = 1 kg; ; BODY b { box = (1 cm, 2 cm, 3 cm); } }",
      "TEMPLATE LEG(side, len = 3 cm, k = -(2 + 1)) { LINK a { length = len * side; } }",
      "TEMPLATE LEG() : LINK { }",
      "TEMPLATE T(a = (1, 2)) : CHAIN { x = a; }",
      "LEG lf(side = 1, 2 cm, k = sin(30 deg));",
      "LEG lf();",
      "p = (alpha = 0, a = 3 cm, d = 0, theta = -90 deg);",
      "q = (1), ((2)), (a = (3)), ((b = 4)), ();",
      "v = -2^2, +3, - -x, 2^3^4, a * b / c + d - e * f;",
      "w = f(), g(1), h(1, (2, 3), x.y), \"s\\\"t\\n\", true, false;",
      "record = bot0.*.femur.Joint_Angle, a.b, c;",
      "PANEL t { bot0.brain.kp; 1 + 2; (a, b); \"x\"; }",
      "x = 1e-3 s, .5, 2.5E+4 kg, 12 cm;",
      "A a { }",
      "A b { C d { E f { g = (1, (2, (3, h = 4))); } } }",
      "x = 1 + 2 + 3 + 4 + 5 * 6 * 7 ^ 8 ^ -9;",
  };
  for (const char* c : cases) expectSameAst(c, c);
}

TEST(ParsePaths, AgreeOnTheRepositoryFiles) {
  int files = 0;
  for (const char* dir : {CHITIN_EXAMPLES_DIR, CHITIN_TEST_DATA_DIR}) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
      if (entry.path().extension() != ".chitin") continue;
      std::ifstream in(entry.path(), std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      SourceManager sources;
      DiagnosticEngine diags(sources);
      FileId file = sources.add(entry.path().string(), text.str());
      if (!parse_detail::parseFileVia(ParsePath::Tree, file, sources, diags)) continue;  // syntax errors
      expectSameAst(text.str(), entry.path().string());
      ++files;
    }
  }
  EXPECT_GT(files, 10);
}

TEST(ParsePaths, AgreeWhereTheFileIsCutIntoPieces) {
  // The threaded path cuts the file into pieces after top-level statements
  // (eleven cuts when forced, spread evenly over the bytes); the cuts below
  // fall in many places (after ';', after '}', between empty statements, just
  // before the end, several wanted inside one long block).
  const char* cases[] = {
      "a = 1; b = 2;",
      "ROBOT r { x = 1; } ROBOT s { y = (1, 2); }",
      "x = 1;;;; ;; y = 2;",
      "A a { } ;",
      "A a { b = 1; c = 2; d = 3; e = 4; f = 5; g = 6; } z = 0;",
      "TEMPLATE T(a = (1, 2)) : CHAIN { x = a; } T t(a = 3); P p { q.r; 1 + 2; }",
      "const K = 2 cm; LEG lf(side = 1, 2 cm, k = sin(30 deg)); include \"x.chitin\";",
  };
  for (const char* c : cases) expectSameAst(c, c);
  // Many statements, so that every piece holds a good number.
  std::string big;
  for (int i = 0; i < 500; ++i)
    big += "ROBOT r" + std::to_string(i) + " { mass = " + std::to_string(i) + " kg; p = (a = 1, b = -2 ^ 3); }\n";
  expectSameAst(big, "500 robots");
}

TEST(ParsePaths, TwoThreadsGiveUpOnAnErrorInEitherHalf) {
  // The last one's second half starts with a token no statement starts with:
  // the parser fails there before consuming anything.
  for (const std::string& text : {std::string("a = ; b = 2; c = 3; d = 4;"), std::string("a = 1; b = 2; c = 3; d = ;"),
                                  std::string("a = 1; b = 2; ) c = 3;")}) {
    SourceManager sources;
    DiagnosticEngine diags(sources);
    FileId file = sources.add("t.chitin", text);
    EXPECT_FALSE(parse_detail::parseFileVia(ParsePath::Split, file, sources, diags).has_value()) << text;
    EXPECT_FALSE(diags.hasErrors()) << text;
  }
}

TEST(ParsePaths, StreamingGivesUpWhereTheTreePathReports) {
  // Out-of-range numbers and too-deep expressions are reported by the tree
  // path; the streaming path only gives up, silently.
  std::string deep = "x = 1";
  for (int i = 0; i < 1100; ++i) deep += " + 1";
  deep += ";";
  for (const std::string& text : {std::string("x = 1e999;"), deep, std::string("x = ;")}) {
    SourceManager sources;
    DiagnosticEngine diags(sources);
    FileId file = sources.add("t.chitin", text);
    EXPECT_FALSE(parse_detail::parseFileVia(ParsePath::Streaming, file, sources, diags).has_value());
    EXPECT_FALSE(diags.hasErrors());
    EXPECT_FALSE(parse_detail::parseFileVia(ParsePath::Tree, file, sources, diags).has_value());
    EXPECT_TRUE(diags.hasErrors());
  }
}

}  // namespace
}  // namespace chitin
