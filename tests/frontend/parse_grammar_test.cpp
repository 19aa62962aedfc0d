// Parser tests: the shapes of statements and expressions, and their positions.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "ast/ast.h"
#include "diagnostics/diagnostics.h"
#include "parse/parse.h"

namespace chitin {
namespace {

using ast::Expr;
using ast::Statement;

struct Parsed {
  SourceManager sources;
  DiagnosticEngine diags{sources};
  std::optional<ast::File> file;

  std::string messages() const {
    std::ostringstream out;
    diags.render(out, false);
    return out.str();
  }
};

std::unique_ptr<Parsed> parse(const std::string& text) {
  auto p = std::make_unique<Parsed>();
  FileId id = p->sources.add("test.chitin", text);
  p->file = parseFile(id, p->sources, p->diags);
  return p;
}

// Parses text that must be valid and returns its statements.
std::vector<Statement> statements(const std::string& text) {
  auto p = parse(text);
  EXPECT_TRUE(p->file.has_value()) << p->messages();
  EXPECT_FALSE(p->diags.hasErrors()) << p->messages();
  return p->file ? p->file->statements : std::vector<Statement>{};
}

// The value of `x = <text>;`.
Expr value(const std::string& text) {
  auto s = statements("x = " + text + ";");
  EXPECT_EQ(s.size(), 1u);
  if (s.empty()) return {};
  EXPECT_EQ(s[0].kind, Statement::Kind::Property);
  return s[0].value;
}

// A compact rendering of an expression for structural comparisons.
std::string show(const Expr& e) {
  switch (e.kind) {
    case Expr::Kind::Number: {
      std::ostringstream o;
      o << e.number;
      return e.unit.empty() ? o.str() : o.str() + "[" + e.unit + "]";
    }
    case Expr::Kind::String: return "\"" + e.text() + "\"";
    case Expr::Kind::Bool: return e.boolean ? "true" : "false";
    case Expr::Kind::Reference: {
      std::string s;
      for (std::size_t i = 0; i < e.path().size(); ++i) s += (i ? "." : "") + e.path()[i];
      return s;
    }
    case Expr::Kind::Unary: return std::string("(") + e.op + show(e.children[0]) + ")";
    case Expr::Kind::Binary:
      return "(" + show(e.children[0]) + " " + e.op + " " + show(e.children[1]) + ")";
    case Expr::Kind::Call:
    case Expr::Kind::Tuple:
    case Expr::Kind::List: {
      std::string s = e.kind == Expr::Kind::Call ? e.text() + "(" : e.kind == Expr::Kind::Tuple ? "(" : "[";
      for (std::size_t i = 0; i < e.children.size(); ++i) {
        if (i) s += ", ";
        if (e.kind == Expr::Kind::Tuple && i < e.names().size() && !e.names()[i].empty()) s += e.names()[i] + "=";
        s += show(e.children[i]);
      }
      return s + (e.kind == Expr::Kind::List ? "]" : ")");
    }
  }
  return "?";
}

std::string readData(const std::string& name) {
  std::ifstream in(std::string(CHITIN_TEST_DATA_DIR) + "/parse/" + name, std::ios::binary);
  EXPECT_TRUE(in.good()) << name;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void expectRange(const SourceRange& r, unsigned line, unsigned col, unsigned end_line, unsigned end_col) {
  EXPECT_TRUE(r.valid());
  EXPECT_EQ(r.line, line);
  EXPECT_EQ(r.col, col);
  EXPECT_EQ(r.end_line, end_line);
  EXPECT_EQ(r.end_col, end_col);
}

// ------------------------------------------------------------------ expressions

TEST(ParseExpr, Precedence) {
  EXPECT_EQ(show(value("1 + 2 * 3")), "(1 + (2 * 3))");
  EXPECT_EQ(show(value("1 - 2 - 3")), "((1 - 2) - 3)");
  EXPECT_EQ(show(value("8 / 4 / 2")), "((8 / 4) / 2)");
  EXPECT_EQ(show(value("(1 + 2) * 3")), "((1 + 2) * 3)");
  EXPECT_EQ(show(value("2 ^ 3 ^ 2")), "(2 ^ (3 ^ 2))");
  EXPECT_EQ(show(value("-2 ^ 2")), "(-(2 ^ 2))");
  EXPECT_EQ(show(value("2 ^ -1")), "(2 ^ (-1))");
  EXPECT_EQ(show(value("-a * b")), "((-a) * b)");
  EXPECT_EQ(show(value("- -3")), "(-(-3))");
  EXPECT_EQ(show(value("+3")), "(+3)");
  EXPECT_EQ(show(value("a * b ^ 2 + c")), "((a * (b ^ 2)) + c)");
}

TEST(ParseExpr, Numbers) {
  EXPECT_EQ(value("12").number, 12.0);
  EXPECT_EQ(value("0.5").number, 0.5);
  EXPECT_EQ(value(".5").number, 0.5);
  EXPECT_EQ(value("1e-3").number, 1e-3);
  EXPECT_EQ(value("2.5E+4").number, 2.5e4);
  EXPECT_EQ(value("7E2").number, 700.0);
}

TEST(ParseExpr, Units) {
  Expr e = value("4 ms");
  EXPECT_EQ(e.kind, Expr::Kind::Number);
  EXPECT_EQ(e.number, 4.0);
  EXPECT_EQ(e.unit, "ms");
  EXPECT_EQ(show(value("1.2kg")), "1.2[kg]");
  EXPECT_EQ(show(value("2 m/s")), "(2[m] / s)");
  EXPECT_EQ(show(value("9.81 m/s^2")), "(9.81[m] / (s ^ 2))");
  EXPECT_EQ(show(value("side * 90 deg")), "(side * 90[deg])");
  EXPECT_EQ(show(value("-12 cm")), "(-12[cm])");
  EXPECT_EQ(show(value("1e-3m")), "0.001[m]");
  // The unit range and the number range (which covers the unit).
  Expr u = value("30   deg");
  expectRange(u.unitRange(), 1, 10, 1, 13);
  expectRange(u.range, 1, 5, 1, 13);
  // A unit on the next line: its range is worked out from where the number's ends.
  Expr split = value("30\n  deg");
  expectRange(split.unitRange(), 2, 3, 2, 6);
  expectRange(split.range, 1, 5, 2, 6);
}

TEST(ParseExpr, StringsAndBooleans) {
  EXPECT_EQ(value("\"SimplePD\"").text(), "SimplePD");
  EXPECT_EQ(value(R"("a\"b\\c\nd\te")").text(), "a\"b\\c\nd\te");
  EXPECT_EQ(value("\"\"").text(), "");
  EXPECT_EQ(value("\"h\xc3\xa9llo\"").text(), "h\xc3\xa9llo");
  EXPECT_EQ(value("true").kind, Expr::Kind::Bool);
  EXPECT_TRUE(value("true").boolean);
  EXPECT_FALSE(value("false").boolean);
}

TEST(ParseExpr, Tuples) {
  EXPECT_EQ(show(value("(0, 0, 9 cm)")), "(0, 0, 9[cm])");
  EXPECT_EQ(show(value("()")), "()");
  EXPECT_EQ(value("()").kind, Expr::Kind::Tuple);
  // (x) is x, not a 1-tuple
  EXPECT_EQ(value("(x)").kind, Expr::Kind::Reference);
  EXPECT_EQ(show(value("((1, 2), (3, 4))")), "((1, 2), (3, 4))");
  EXPECT_EQ(show(value("(-60 deg, 60 deg)")), "((-60[deg]), 60[deg])");
}

TEST(ParseExpr, NamedTuples) {
  Expr e = value("(alpha = 90 deg, a = COXA, d = 0, theta = 0)");
  ASSERT_EQ(e.kind, Expr::Kind::Tuple);
  ASSERT_EQ(e.children.size(), 4u);
  EXPECT_EQ(e.names(), (std::vector<std::string>{"alpha", "a", "d", "theta"}));
  EXPECT_EQ(show(e), "(alpha=90[deg], a=COXA, d=0, theta=0)");
  // mixed positional and named; a single named element is still a tuple
  EXPECT_EQ(show(value("(1, b = 2)")), "(1, b=2)");
  Expr one = value("(k = 3)");
  EXPECT_EQ(one.kind, Expr::Kind::Tuple);
  EXPECT_EQ(one.names(), std::vector<std::string>{"k"});
}

TEST(ParseExpr, Lists) {
  Expr e = value("a.b, c.d, 3");
  ASSERT_EQ(e.kind, Expr::Kind::List);
  EXPECT_EQ(show(e), "[a.b, c.d, 3]");
  expectRange(e.range, 1, 5, 1, 16);
  // one item: no list
  EXPECT_EQ(value("a.b").kind, Expr::Kind::Reference);
  // commas inside a tuple do not make a list
  EXPECT_EQ(value("(1, 2)").kind, Expr::Kind::Tuple);
}

TEST(ParseExpr, ReferencesAndWildcards) {
  Expr e = value("robot1.leg1.segment1.Joint_Angle");
  ASSERT_EQ(e.kind, Expr::Kind::Reference);
  EXPECT_EQ(e.path(), (std::vector<std::string>{"robot1", "leg1", "segment1", "Joint_Angle"}));
  ASSERT_EQ(e.segmentRanges().size(), 4u);
  expectRange(e.segmentRanges()[0], 1, 5, 1, 11);
  expectRange(e.segmentRanges()[1], 1, 12, 1, 16);
  expectRange(e.segmentRanges()[3], 1, 26, 1, 37);
  expectRange(e.range, 1, 5, 1, 37);

  Expr w = value("simplebot.*.femur.Joint_Angle");
  EXPECT_EQ(w.path(), (std::vector<std::string>{"simplebot", "*", "femur", "Joint_Angle"}));
  expectRange(w.segmentRanges()[1], 1, 15, 1, 16);
  EXPECT_EQ(show(value("a.*")), "a.*");
  EXPECT_EQ(show(value("a.* , b")), "[a.*, b]");
  // a wildcard is not a multiplication, but a '*' after a name is
  EXPECT_EQ(show(value("a*b")), "(a * b)");
}

TEST(ParseExpr, Calls) {
  Expr e = value("rpy(0, 0, side * 90 deg)");
  ASSERT_EQ(e.kind, Expr::Kind::Call);
  EXPECT_EQ(e.text(), "rpy");
  EXPECT_EQ(show(e), "rpy(0, 0, (side * 90[deg]))");
  expectRange(e.range, 1, 5, 1, 29);
  EXPECT_EQ(show(value("f()")), "f()");
  EXPECT_EQ(show(value("sqrt(2) * 3")), "(sqrt(2) * 3)");
}

TEST(ParseExpr, ParseExpressionEntryPoint) {
  SourceManager sources;
  DiagnosticEngine diags(sources);
  auto e = parseExpression(sources.add("--set", "(0, 0, 9 cm)"), sources, diags);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(show(*e), "(0, 0, 9[cm])");
  auto k = parseExpression(sources.add("--set", "1.2kg"), sources, diags);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(show(*k), "1.2[kg]");
  auto l = parseExpression(sources.add("--set", "a.b, c"), sources, diags);
  ASSERT_TRUE(l.has_value());
  EXPECT_EQ(show(*l), "[a.b, c]");
  EXPECT_FALSE(diags.hasErrors());
  auto bad = parseExpression(sources.add("--set", "1.2kg;"), sources, diags);
  EXPECT_FALSE(bad.has_value());
  EXPECT_TRUE(diags.hasErrors());
}

// ------------------------------------------------------------------- statements

TEST(ParseStmt, PropertyAndEntry) {
  auto s = statements("mass = 20 g;\nsimplebot.kneebrain.kp;\n");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].kind, Statement::Kind::Property);
  EXPECT_EQ(s[0].name, "mass");
  expectRange(s[0].name_range, 1, 1, 1, 5);
  expectRange(s[0].range, 1, 1, 1, 13);
  EXPECT_EQ(s[1].kind, Statement::Kind::Entry);
  EXPECT_EQ(show(s[1].value), "simplebot.kneebrain.kp");
  expectRange(s[1].range, 2, 1, 2, 24);
}

TEST(ParseStmt, Blocks) {
  auto s = statements("ROBOT simplebot {\n  BODY base { mass = 1 kg; }\n}\n");
  ASSERT_EQ(s.size(), 1u);
  const Statement& robot = s[0];
  EXPECT_EQ(robot.kind, Statement::Kind::Block);
  EXPECT_EQ(robot.keyword, "ROBOT");
  EXPECT_EQ(robot.name, "simplebot");
  expectRange(robot.keyword_range, 1, 1, 1, 6);
  expectRange(robot.name_range, 1, 7, 1, 16);
  expectRange(robot.range, 1, 1, 3, 2);
  ASSERT_EQ(robot.body.size(), 1u);
  const Statement& body = robot.body[0];
  EXPECT_EQ(body.keyword, "BODY");
  EXPECT_EQ(body.name, "base");
  expectRange(body.range, 2, 3, 2, 29);
  ASSERT_EQ(body.body.size(), 1u);
  EXPECT_EQ(body.body[0].name, "mass");
  // Block kinds are any identifier, lower case too; empty bodies are fine.
  auto t = statements("whatever thing {}");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].keyword, "whatever");
  EXPECT_TRUE(t[0].body.empty());
}

TEST(ParseStmt, IncludeAndConst) {
  auto s = statements("include \"materials.chitin\";\nconst COXA  = 3 cm;\n");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].kind, Statement::Kind::Include);
  EXPECT_EQ(s[0].name, "materials.chitin");
  expectRange(s[0].name_range, 1, 9, 1, 27);
  expectRange(s[0].keyword_range, 1, 1, 1, 8);
  EXPECT_EQ(s[1].kind, Statement::Kind::Const);
  EXPECT_EQ(s[1].name, "COXA");
  expectRange(s[1].name_range, 2, 7, 2, 11);
  EXPECT_EQ(show(s[1].value), "3[cm]");
}

TEST(ParseStmt, Templates) {
  auto s = statements(
      "TEMPLATE LEG(side, x = 0) {\n"
      "  LINK coxa { mass = 20 g; }\n"
      "}\n"
      "TEMPLATE FOOT() : CONTACT { radius = 5 mm; }\n");
  ASSERT_EQ(s.size(), 2u);
  const Statement& leg = s[0];
  EXPECT_EQ(leg.kind, Statement::Kind::Template);
  EXPECT_EQ(leg.name, "LEG");
  EXPECT_EQ(leg.keyword, "CHAIN");
  expectRange(leg.keyword_range, 1, 1, 1, 9);  // defaulted kind: points at TEMPLATE
  expectRange(leg.name_range, 1, 10, 1, 13);
  ASSERT_EQ(leg.params().size(), 2u);
  EXPECT_EQ(leg.params()[0].name, "side");
  EXPECT_FALSE(leg.params()[0].default_value.has_value());
  expectRange(leg.params()[0].range, 1, 14, 1, 18);
  EXPECT_EQ(leg.params()[1].name, "x");
  ASSERT_TRUE(leg.params()[1].default_value.has_value());
  EXPECT_EQ(leg.params()[1].default_value->number, 0.0);
  ASSERT_EQ(leg.body.size(), 1u);
  EXPECT_EQ(leg.body[0].keyword, "LINK");

  const Statement& foot = s[1];
  EXPECT_EQ(foot.keyword, "CONTACT");
  expectRange(foot.keyword_range, 4, 19, 4, 26);
  EXPECT_TRUE(foot.params().empty());
  ASSERT_EQ(foot.body.size(), 1u);
}

TEST(ParseStmt, Instantiations) {
  auto s = statements("LEG leftfront  (side =  1, x =  12 cm);\nLEG l2(-1, x = 0);\nFOOT f();\n");
  ASSERT_EQ(s.size(), 3u);
  const Statement& lf = s[0];
  EXPECT_EQ(lf.kind, Statement::Kind::Instantiation);
  EXPECT_EQ(lf.keyword, "LEG");
  EXPECT_EQ(lf.name, "leftfront");
  ASSERT_EQ(lf.args().size(), 2u);
  EXPECT_EQ(lf.args()[0].name, "side");
  expectRange(lf.args()[0].range, 1, 17, 1, 21);
  EXPECT_EQ(show(lf.args()[0].value), "1");
  EXPECT_EQ(lf.args()[1].name, "x");
  EXPECT_EQ(show(lf.args()[1].value), "12[cm]");
  expectRange(lf.range, 1, 1, 1, 40);

  const Statement& l2 = s[1];
  ASSERT_EQ(l2.args().size(), 2u);
  EXPECT_EQ(l2.args()[0].name, "");  // positional
  EXPECT_EQ(show(l2.args()[0].value), "(-1)");
  expectRange(l2.args()[0].range, 2, 8, 2, 10);
  EXPECT_EQ(l2.args()[1].name, "x");
  EXPECT_TRUE(s[2].args().empty());
}

TEST(ParseStmt, CommentsAndEmptyStatements) {
  auto s = statements(
      "// line comment\n"
      "a = 1; /* block\n comment */ b = 2; // trailing\n"
      "/**/ c = 3 /* inside */ + 4;;\n"
      "BLOCK x { };\n"
      "/* a ** star * ful / comment **/ d = 5;");
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(s[0].name, "a");
  EXPECT_EQ(s[1].name, "b");
  expectRange(s[1].name_range, 3, 13, 3, 14);
  EXPECT_EQ(show(s[2].value), "(3 + 4)");
  EXPECT_EQ(s[3].keyword, "BLOCK");
  EXPECT_EQ(s[4].name, "d");
}

TEST(ParseStmt, PositionsCountBytesAndSurviveCRLF) {
  // Columns count bytes (like GCC and clang): "é" is two bytes.
  auto s = statements("s = \"\xc3\xa9\"; t = 1;\r\nu = 2;");
  ASSERT_EQ(s.size(), 3u);
  expectRange(s[0].value.range, 1, 5, 1, 9);
  expectRange(s[1].name_range, 1, 11, 1, 12);
  expectRange(s[2].name_range, 2, 1, 2, 2);
  // A UTF-8 byte-order mark is allowed and skipped.
  auto b = statements("\xef\xbb\xbfk = 1;");
  ASSERT_EQ(b.size(), 1u);
  expectRange(b[0].name_range, 1, 4, 1, 5);
  expectRange(b[0].value.range, 1, 8, 1, 9);
  // A stray U+FEFF later in the file is whitespace too.
  auto m = statements("k = 1;\xef\xbb\xbf x = 2;");
  ASSERT_EQ(m.size(), 2u);
  expectRange(m[1].value.range, 1, 15, 1, 16);
}

TEST(ParseStmt, KeywordsAreReserved) {
  auto p = parse("const = 3;");
  EXPECT_FALSE(p->file.has_value());
  auto q = parse("TEMPLATE x { }");  // parameters are required
  EXPECT_FALSE(q->file.has_value());
}

// -------------------------------------------------------------- whole files

TEST(ParseFiles, SeedPaperStub) {
  auto s = statements(readData("seed_stub.chitin"));
  ASSERT_EQ(s.size(), 1u);
  const Statement& c = s[0];
  EXPECT_EQ(c.keyword, "CONTROLLER");
  EXPECT_EQ(c.name, "jointbrain");
  ASSERT_EQ(c.body.size(), 5u);
  EXPECT_EQ(c.body[0].name, "class");
  EXPECT_EQ(c.body[0].value.text(), "SimplePD");
  EXPECT_EQ(c.body[1].name, "samplerate");
  EXPECT_EQ(c.body[1].value.number, 0.001);
  const Statement& angle = c.body[2];
  EXPECT_EQ(angle.keyword, "INPUTVAR");
  EXPECT_EQ(angle.name, "angle");
  ASSERT_EQ(angle.body.size(), 5u);
  EXPECT_EQ(show(angle.body[0].value), "robot1.leg1.segment1.Joint_Angle");
  expectRange(angle.body[0].name_range, 5, 5, 5, 12);
  EXPECT_EQ(angle.body[3].name, "noisemodel");
  EXPECT_EQ(show(angle.body[3].value), "uniform");
  EXPECT_EQ(angle.body[4].name, "noiseamplitude");
  EXPECT_EQ(c.body[3].name, "goal");
  EXPECT_EQ(c.body[4].keyword, "OUTPUTVAR");
  EXPECT_EQ(c.body[4].name, "torque");
  expectRange(c.range, 1, 1, 13, 2);
}

TEST(ParseFiles, LanguageSketch) {
  auto s = statements(readData("sketch.chitin"));
  ASSERT_EQ(s.size(), 8u);
  EXPECT_EQ(s[0].kind, Statement::Kind::Include);
  EXPECT_EQ(s[3].name, "TIBIA");
  const Statement& leg = s[4];
  EXPECT_EQ(leg.kind, Statement::Kind::Template);
  ASSERT_EQ(leg.body.size(), 5u);
  const Statement& femur = leg.body[3];
  EXPECT_EQ(femur.name, "femur");
  EXPECT_EQ(show(femur.body[0].value), "(alpha=90[deg], a=COXA, d=0, theta=0)");
  const Statement& tibia = leg.body[4];
  ASSERT_EQ(tibia.body.size(), 4u);
  EXPECT_EQ(tibia.body[3].keyword, "CONTACT");

  const Statement& robot = s[5];
  EXPECT_EQ(robot.name, "simplebot");
  ASSERT_EQ(robot.body.size(), 10u);
  EXPECT_EQ(robot.body[1].kind, Statement::Kind::Instantiation);
  EXPECT_EQ(robot.body[3].name, "leftrear");
  EXPECT_EQ(show(robot.body[3].args()[1].value), "(-12[cm])");

  const Statement& walk = s[7];
  EXPECT_EQ(walk.keyword, "EXPERIMENT");
  const Statement& log = walk.body[4];
  EXPECT_EQ(log.keyword, "LOG");
  EXPECT_EQ(show(log.body[2].value), "[simplebot.*.femur.Joint_Angle, simplebot.base.Body_Position]");
  const Statement& panel = walk.body.back();
  EXPECT_EQ(panel.keyword, "PANEL");
  ASSERT_EQ(panel.body.size(), 2u);
  EXPECT_EQ(panel.body[0].kind, Statement::Kind::Entry);
  EXPECT_EQ(show(panel.body[1].value), "simplebot.kneebrain.angle.delay");
}

TEST(ParseFiles, Examples) {
  // Every shipped example must at least parse (their meaning is checked elsewhere).
  std::string dir = CHITIN_EXAMPLES_DIR;
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) GTEST_SKIP() << "no examples yet";
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir, ec)) {
    if (entry.path().extension() != ".chitin") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    auto p = parse(text.str());
    EXPECT_TRUE(p->file.has_value()) << entry.path() << "\n" << p->messages();
  }
}

}  // namespace
}  // namespace chitin
