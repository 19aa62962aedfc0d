// The instantiate_templates pass, on syntax trees built by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "ast/ast.h"
#include "diagnostics/diagnostics.h"
#include "parse/parse.h"
#include "passes/evaluate_constants.h"
#include "passes/instantiate_templates.h"

namespace chitin {
namespace {

using ast::Expr;
using ast::Statement;

std::uint32_t g_line = 1;
SourceRange next() {
  std::uint32_t line = g_line++;
  return SourceRange{0, line, 1, line, 5};
}

Expr num(double v, std::string unit = "") {
  Expr e;
  e.kind = Expr::Kind::Number;
  e.number = v;
  e.unit = std::move(unit);
  e.range = next();
  return e;
}
Expr ref(std::string name) {
  Expr e;
  e.kind = Expr::Kind::Reference;
  e.range = next();
  e.setPath({std::move(name)}, {e.range});
  return e;
}
Expr bin(char op, Expr a, Expr b) {
  Expr e;
  e.kind = Expr::Kind::Binary;
  e.op = op;
  e.range = a.range.to(b.range);
  e.children = {std::move(a), std::move(b)};
  return e;
}
Statement prop(std::string name, Expr v) {
  Statement s;
  s.kind = Statement::Kind::Property;
  s.name = std::move(name);
  s.range = s.name_range = next();
  s.value = std::move(v);
  return s;
}
Statement cnst(std::string name, Expr v) {
  Statement s = prop(std::move(name), std::move(v));
  s.kind = Statement::Kind::Const;
  return s;
}
Statement block(std::string kw, std::string name, std::vector<Statement> body) {
  Statement s;
  s.kind = Statement::Kind::Block;
  s.keyword = std::move(kw);
  s.name = std::move(name);
  s.range = s.name_range = s.keyword_range = next();
  s.body = std::move(body);
  return s;
}
ast::TemplateParam param(std::string name) {
  ast::TemplateParam p;
  p.name = std::move(name);
  p.range = next();
  return p;
}
ast::TemplateParam param(std::string name, Expr def) {
  ast::TemplateParam p = param(std::move(name));
  p.default_value = std::move(def);
  return p;
}
Statement tmpl(std::string name, std::vector<ast::TemplateParam> params, std::vector<Statement> body,
               std::string kind = "") {
  Statement s;
  s.kind = Statement::Kind::Template;
  s.name = std::move(name);
  s.keyword = std::move(kind);
  s.range = s.name_range = next();
  s.mutableParams() = std::move(params);
  s.body = std::move(body);
  return s;
}
ast::Argument arg(std::string name, Expr v) {
  ast::Argument a;
  a.name = std::move(name);
  a.range = next();
  a.value = std::move(v);
  return a;
}
Statement inst(std::string tmpl_name, std::string name, std::vector<ast::Argument> args = {}) {
  Statement s;
  s.kind = Statement::Kind::Instantiation;
  s.keyword = std::move(tmpl_name);
  s.name = std::move(name);
  s.range = s.keyword_range = s.name_range = next();
  s.mutableArgs() = std::move(args);
  return s;
}

class Templates : public ::testing::Test {
protected:
  Templates() : diags(sources) {
    std::string text;
    for (int i = 0; i < 400; ++i) text += "line " + std::to_string(i + 1) + "\n";
    sources.add("test.chitin", text);
    g_line = 1;
    file.file = 0;
  }

  void run() {
    evaluateConstants(file, diags);
    instantiateTemplates(file, diags);
  }
  std::string rendered() const {
    std::ostringstream out;
    diags.render(out, false);
    return out.str();
  }
  const Statement* find(const std::vector<Statement>& body, const std::string& name) const {
    for (const Statement& s : body) {
      if (s.name == name && s.kind != Statement::Kind::Template) return &s;
    }
    return nullptr;
  }

  /// TEMPLATE LEG(side, x = 12 cm) { attach = (side * 6 cm); const L = x * 2;
  ///                                 LINK femur { length = L; } }
  Statement leg() {
    return tmpl("LEG", {param("side"), param("x", num(12, "cm"))},
                {prop("attach", bin('*', ref("side"), num(6, "cm"))),
                 cnst("L", bin('*', ref("x"), num(2))),
                 block("LINK", "femur", {prop("length", ref("L"))})});
  }

  SourceManager sources;
  DiagnosticEngine diags;
  ast::File file;
};

TEST_F(Templates, NamedPositionalAndDefaults) {
  file.statements.push_back(leg());
  file.statements.push_back(block("ROBOT", "bot", {
      inst("LEG", "lf", {arg("side", num(1)), arg("x", num(5, "cm"))}),
      inst("LEG", "rf", {arg("", num(-1))}),
      inst("LEG", "rm", {arg("", num(-1)), arg("", num(3, "cm"))}),
      inst("LEG", "lm", {arg("", num(1)), arg("x", num(0))}),
  }));
  run();
  ASSERT_FALSE(diags.hasErrors()) << rendered();
  const Statement& robot = file.statements[1];
  ASSERT_EQ(robot.body.size(), 4u);
  const Statement& lf = robot.body[0];
  EXPECT_EQ(lf.kind, Statement::Kind::Block);
  EXPECT_EQ(lf.keyword, "CHAIN");
  EXPECT_EQ(lf.name, "lf");
  ASSERT_EQ(lf.body.size(), 3u);
  EXPECT_NEAR(lf.body[0].evaluated->number, 0.06, 1e-12);
  EXPECT_NEAR(lf.body[1].evaluated->number, 0.10, 1e-12);
  EXPECT_NEAR(lf.body[2].body[0].evaluated->number, 0.10, 1e-12);
  EXPECT_EQ(lf.instantiatedFrom(), std::vector<std::string>{"LEG"});
  ASSERT_EQ(lf.instantiatedAt().size(), 1u);
  EXPECT_EQ(lf.instantiatedAt()[0].line, robot.body[0].range.line);
  // Blocks inside the instance carry the chain too.
  EXPECT_EQ(lf.body[2].instantiatedFrom(), std::vector<std::string>{"LEG"});

  const Statement& rf = robot.body[1];  // default x = 12 cm
  EXPECT_NEAR(rf.body[0].evaluated->number, -0.06, 1e-12);
  EXPECT_NEAR(rf.body[1].evaluated->number, 0.24, 1e-12);
  EXPECT_NEAR(robot.body[2].body[1].evaluated->number, 0.06, 1e-12);
  EXPECT_NEAR(robot.body[3].body[1].evaluated->number, 0.0, 1e-12);

  // The template itself stays, unevaluated.
  EXPECT_EQ(file.statements[0].kind, Statement::Kind::Template);
  EXPECT_FALSE(file.statements[0].body[0].evaluated);
}

TEST_F(Templates, KindDefaultsUseEarlierParametersAndOuterConsts) {
  file.statements.push_back(cnst("UNIT", num(2, "cm")));
  file.statements.push_back(tmpl("SEG", {param("n"), param("len", bin('*', ref("n"), ref("UNIT")))},
                                 {prop("length", ref("len"))}, "LINK"));
  file.statements.push_back(inst("SEG", "s", {arg("n", num(3))}));
  run();
  ASSERT_FALSE(diags.hasErrors()) << rendered();
  const Statement& s = file.statements[2];
  EXPECT_EQ(s.keyword, "LINK");
  EXPECT_NEAR(s.body[0].evaluated->number, 0.06, 1e-12);
}

TEST_F(Templates, ArgumentsSeeTheSiteScope) {
  file.statements.push_back(leg());
  file.statements.push_back(block("ROBOT", "bot", {
      cnst("S", num(-1)),
      inst("LEG", "l", {arg("side", ref("S"))}),
  }));
  run();
  ASSERT_FALSE(diags.hasErrors()) << rendered();
  EXPECT_NEAR(file.statements[1].body[1].body[0].evaluated->number, -0.06, 1e-12);
}

TEST_F(Templates, NestedTemplates) {
  file.statements.push_back(tmpl("FOOT", {param("r")}, {prop("radius", ref("r"))}, "CONTACT"));
  file.statements.push_back(tmpl("LEG", {param("side")},
                                 {cnst("R", bin('*', ref("side"), num(5, "mm"))),
                                  block("LINK", "tibia", {inst("FOOT", "foot", {arg("r", ref("R"))})})}));
  file.statements.push_back(block("ROBOT", "bot", {inst("LEG", "lf", {arg("side", num(2))})}));
  run();
  ASSERT_FALSE(diags.hasErrors()) << rendered();
  const Statement& lf = file.statements[2].body[0];
  const Statement& foot = lf.body[1].body[0];
  EXPECT_EQ(foot.kind, Statement::Kind::Block);
  EXPECT_EQ(foot.keyword, "CONTACT");
  EXPECT_NEAR(foot.body[0].evaluated->number, 0.01, 1e-12);
  EXPECT_EQ(foot.instantiatedFrom(), (std::vector<std::string>{"LEG", "FOOT"}));
  ASSERT_EQ(foot.instantiatedAt().size(), 2u);
  EXPECT_EQ(foot.instantiatedAt()[0].line, lf.range.line);
}

TEST_F(Templates, InstantiationNotesOnErrorsInside) {
  file.statements.push_back(tmpl("FOOT", {param("r")},
                                 {prop("radius", bin('+', ref("r"), num(1, "s")))}));
  file.statements.push_back(tmpl("LEG", {}, {inst("FOOT", "foot", {arg("r", num(1, "cm"))})}));
  file.statements.push_back(inst("LEG", "lf"));
  run();
  ASSERT_EQ(diags.errorCount(), 1u) << rendered();
  const Diagnostic& d = diags.diagnostics()[0];
  EXPECT_EQ(d.message, "cannot add s to m: the dimensions differ");
  ASSERT_EQ(d.notes.size(), 2u);
  EXPECT_EQ(d.notes[0].message, "in instantiation of template 'FOOT' here");  // innermost first
  EXPECT_EQ(d.notes[0].range.line, file.statements[1].body[0].range.line);
  EXPECT_EQ(d.notes[1].message, "in instantiation of template 'LEG' here");
  EXPECT_EQ(d.notes[1].range.line, file.statements[2].range.line);
}

TEST_F(Templates, UnknownTemplate) {
  file.statements.push_back(leg());
  file.statements.push_back(inst("LGE", "lf", {arg("side", num(1))}));
  run();
  ASSERT_EQ(diags.errorCount(), 1u);
  EXPECT_EQ(diags.diagnostics()[0].message, "unknown template 'LGE'");
  ASSERT_EQ(diags.diagnostics()[0].notes.size(), 1u);
  EXPECT_EQ(diags.diagnostics()[0].notes[0].message, "did you mean 'LEG'?");
  // The failed instantiation is dropped.
  EXPECT_EQ(file.statements.size(), 1u);
}

TEST_F(Templates, TemplatesAreScoped) {
  file.statements.push_back(block("ROBOT", "a", {leg()}));
  file.statements.push_back(inst("LEG", "lf", {arg("side", num(1))}));
  file.statements.push_back(inst("ARM", "arm"));
  file.statements.push_back(tmpl("ARM", {}, {}));
  run();
  ASSERT_EQ(diags.errorCount(), 2u) << rendered();
  EXPECT_EQ(diags.diagnostics()[0].message, "unknown template 'LEG'");
  EXPECT_EQ(diags.diagnostics()[1].message, "template 'ARM' is used before its declaration");
  EXPECT_EQ(diags.diagnostics()[1].notes[0].range.line, file.statements[3].name_range.line);
}

TEST_F(Templates, Redefinition) {
  file.statements.push_back(tmpl("A", {}, {}));
  file.statements.push_back(tmpl("A", {}, {}));
  file.statements.push_back(block("B", "b", {tmpl("A", {}, {})}));  // shadowing is fine
  run();
  ASSERT_EQ(diags.errorCount(), 1u);
  EXPECT_EQ(diags.diagnostics()[0].message, "redefinition of template 'A' in the same block");
  EXPECT_EQ(diags.diagnostics()[0].notes[0].range.line, file.statements[0].name_range.line);
}

TEST_F(Templates, ArgumentErrors) {
  file.statements.push_back(leg());
  file.statements.push_back(inst("LEG", "a"));                                      // missing side
  file.statements.push_back(inst("LEG", "b", {arg("sidee", num(1)), arg("side", num(1))}));
  file.statements.push_back(inst("LEG", "c", {arg("", num(1)), arg("", num(2)), arg("", num(3))}));
  file.statements.push_back(inst("LEG", "d", {arg("", num(1)), arg("side", num(2))}));
  file.statements.push_back(inst("LEG", "e", {arg("side", num(1)), arg("", num(2))}));
  run();
  ASSERT_EQ(diags.errorCount(), 5u) << rendered();
  const auto& ds = diags.diagnostics();
  EXPECT_EQ(ds[0].message, "template 'LEG' needs argument 'side'");
  EXPECT_EQ(ds[0].notes[0].message, "parameter 'side' has no default");
  EXPECT_EQ(ds[0].notes[0].range.line, file.statements[0].params()[0].range.line);
  EXPECT_EQ(ds[1].message, "template 'LEG' has no parameter 'sidee'");
  EXPECT_EQ(ds[1].notes[0].message, "did you mean 'side'?");
  EXPECT_EQ(ds[2].message, "too many arguments for template 'LEG': it takes 2");
  EXPECT_EQ(ds[3].message, "argument 'side' is given twice");
  EXPECT_EQ(ds[3].notes[0].message, "it is first given here");
  EXPECT_EQ(ds[4].message, "a positional argument cannot follow a named argument");
  // Instances are still made (so later passes can find them).
  EXPECT_EQ(file.statements[1].kind, Statement::Kind::Block);
}

TEST_F(Templates, DuplicateParameter) {
  file.statements.push_back(tmpl("T", {param("a"), param("a")}, {}));
  run();
  ASSERT_EQ(diags.errorCount(), 1u);
  EXPECT_EQ(diags.diagnostics()[0].message, "duplicate parameter 'a' in template 'T'");
}

TEST_F(Templates, RecursionLimit) {
  file.statements.push_back(tmpl("R", {}, {prop("x", num(1)), inst("R", "inner")}));
  file.statements.push_back(inst("R", "top"));
  run();
  ASSERT_EQ(diags.errorCount(), 1u);
  const Diagnostic& d = diags.diagnostics()[0];
  EXPECT_EQ(d.message, "template instantiation nested deeper than 64 levels");
  EXPECT_LE(d.notes.size(), 6u);
  EXPECT_EQ(d.notes[0].message, "in instantiation of template 'R' here");
  EXPECT_NE(d.notes[3].message.find("60 more instantiations"), std::string::npos) << d.notes[3].message;
  // 64 levels were made; the 65th was dropped.
  int depth = 0;
  const Statement* s = &file.statements[1];
  while (true) {
    ++depth;
    EXPECT_EQ(s->instantiatedAt().size(), static_cast<std::size_t>(depth));
    const Statement* inner = find(s->body, "inner");
    if (inner == nullptr) break;
    s = inner;
  }
  EXPECT_EQ(depth, kMaxTemplateDepth);
}

TEST_F(Templates, ExponentialTemplatesStop) {
  file.statements.push_back(tmpl("T", {}, {inst("T", "a"), inst("T", "b")}));
  file.statements.push_back(inst("T", "top"));
  run();
  ASSERT_EQ(diags.errorCount(), 2u);  // each limit is reported once
  EXPECT_EQ(diags.diagnostics()[0].message, "template instantiation nested deeper than 64 levels");
  EXPECT_EQ(diags.diagnostics()[1].message,
            "more than " + std::to_string(kMaxTemplateInstances) + " template instances in one description");
}

TEST_F(Templates, ConstsInsideBodiesAreChecked) {
  file.statements.push_back(tmpl("T", {param("p")}, {cnst("p", num(1))}));
  file.statements.push_back(inst("T", "a", {arg("p", num(2))}));
  run();
  ASSERT_EQ(diags.errorCount(), 1u) << rendered();
  EXPECT_EQ(diags.diagnostics()[0].message, "redefinition of 'p' in the same block");
  // The engine puts context notes first, then the diagnostic's own.
  EXPECT_EQ(diags.diagnostics()[0].notes[0].message, "in instantiation of template 'T' here");
  EXPECT_EQ(diags.diagnostics()[0].notes[1].message, "the previous template parameter is here");
}

}  // namespace
}  // namespace chitin

// ---- from source text, through the parser ----

namespace chitin {
namespace {

class TemplatesFromSource : public ::testing::Test {
protected:
  TemplatesFromSource() : diags(sources) {}

  void run(const std::string& text) {
    FileId id = sources.add("legs.chitin", text);
    std::optional<ast::File> parsed = parseFile(id, sources, diags);
    ASSERT_TRUE(parsed) << rendered();
    file = std::move(*parsed);
    evaluateConstants(file, diags);
    instantiateTemplates(file, diags);
  }
  std::string rendered() const {
    std::ostringstream out;
    diags.render(out, false);
    return out.str();
  }

  SourceManager sources;
  DiagnosticEngine diags;
  ast::File file;
};

TEST_F(TemplatesFromSource, SixLegs) {
  run("const COXA = 3 cm;\n"
      "TEMPLATE LEG(side, x) {\n"
      "  attach = (x, side * 6 cm, 0);\n"
      "  orient = rpy(0, 0, side * 90 deg);\n"
      "  LINK coxa { length = COXA; }\n"
      "}\n"
      "ROBOT bot {\n"
      "  LEG leftfront  (side =  1, x =  12 cm);\n"
      "  LEG leftmid    (side =  1, x =   0);\n"
      "  LEG leftrear   (side =  1, x = -12 cm);\n"
      "  LEG rightfront (side = -1, x =  12 cm);\n"
      "  LEG rightmid   (-1, 0);\n"
      "  LEG rightrear  (-1, x = -12 cm);\n"
      "}\n");
  ASSERT_FALSE(diags.hasErrors()) << rendered();
  const ast::Statement& bot = file.statements[2];
  ASSERT_EQ(bot.body.size(), 6u);
  for (const ast::Statement& leg : bot.body) {
    EXPECT_EQ(leg.kind, ast::Statement::Kind::Block);
    EXPECT_EQ(leg.keyword, "CHAIN");
    EXPECT_EQ(leg.instantiatedFrom(), std::vector<std::string>{"LEG"});
    EXPECT_NEAR(leg.body[2].body[0].evaluated->number, 0.03, 1e-12);
  }
  EXPECT_EQ(bot.body[0].name, "leftfront");
  EXPECT_EQ(bot.body[0].body[0].evaluated->str(), "(0.12 m, 0.06 m, 0)");
  EXPECT_EQ(bot.body[5].body[0].evaluated->str(), "(-0.12 m, -0.06 m, 0)");
  EXPECT_NEAR(bot.body[4].body[1].evaluated->elements[2].number, -M_PI / 2, 1e-12);
  EXPECT_EQ(bot.body[3].instantiatedAt()[0].line, 11u);
}

TEST_F(TemplatesFromSource, RenderedInstantiationNotes) {
  run("TEMPLATE FOOT(r) : CONTACT { radius = r + 1 s; }\n"
      "TEMPLATE LEG(side) {\n"
      "  LINK tibia { FOOT foot(r = 5 mm); }\n"
      "}\n"
      "ROBOT bot { LEG lf(side = 1); }\n");
  ASSERT_EQ(diags.errorCount(), 1u);
  std::string text = rendered();
  EXPECT_NE(text.find("legs.chitin:1:39: error: cannot add s to m: the dimensions differ"),
            std::string::npos) << text;
  std::size_t foot = text.find("legs.chitin:3:16: note: in instantiation of template 'FOOT' here");
  std::size_t leg = text.find("legs.chitin:5:13: note: in instantiation of template 'LEG' here");
  EXPECT_NE(foot, std::string::npos) << text;
  EXPECT_NE(leg, std::string::npos) << text;
  EXPECT_LT(foot, leg);  // innermost first
}

TEST_F(TemplatesFromSource, MissingArgumentPointsAtTheParameter) {
  run("TEMPLATE LEG(side, x = 0) { attach = (x, side, 0); }\n"
      "LEG lf(x = 1);\n");
  ASSERT_EQ(diags.errorCount(), 1u);
  std::string text = rendered();
  EXPECT_NE(text.find("legs.chitin:2:5: error: template 'LEG' needs argument 'side'"), std::string::npos)
      << text;
  EXPECT_NE(text.find("legs.chitin:1:14: note: parameter 'side' has no default"), std::string::npos)
      << text;
}

}  // namespace
}  // namespace chitin
