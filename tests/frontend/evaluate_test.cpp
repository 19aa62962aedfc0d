// Expression evaluation (units, dimensions, functions, names) and the
// evaluate_constants pass, on syntax trees built by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "ast/ast.h"
#include "diagnostics/diagnostics.h"
#include "parse/parse.h"
#include "passes/evaluate_constants.h"
#include "passes/evaluate_expression.h"
#include "frontend_test_support.h"

namespace chitin {
namespace {

using ast::Expr;
using ast::Statement;

// ---- builders: each node gets its own line so positions can be checked ----

std::uint32_t g_line = 1;

SourceRange at(std::uint32_t line, std::uint32_t col = 1, std::uint32_t len = 1) {
  return SourceRange{0, line, col, line, col + len};
}
SourceRange next() { return at(g_line++); }

Expr num(double v, std::string unit = "") {
  Expr e;
  e.kind = Expr::Kind::Number;
  e.number = v;
  e.range = next();
  e.unit = std::move(unit);
  return e;
}
Expr ref(const std::string& dotted) {
  Expr e;
  e.kind = Expr::Kind::Reference;
  e.range = next();
  std::vector<std::string> path;
  std::size_t start = 0;
  while (true) {
    std::size_t dot = dotted.find('.', start);
    path.push_back(dotted.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  std::vector<SourceRange> ranges(path.size(), e.range);
  e.setPath(std::move(path), std::move(ranges));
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
Expr neg(Expr a) {
  Expr e;
  e.kind = Expr::Kind::Unary;
  e.op = '-';
  e.range = a.range;
  e.children = {std::move(a)};
  return e;
}
Expr call(std::string fn, std::vector<Expr> args) {
  Expr e;
  e.kind = Expr::Kind::Call;
  e.setText(std::move(fn));
  e.range = next();
  e.children = std::move(args);
  return e;
}
Expr tup(std::vector<Expr> items, std::vector<std::string> names = {}) {
  Expr e;
  e.kind = Expr::Kind::Tuple;
  e.range = next();
  names.resize(items.size());
  e.setNames(std::move(names));
  e.children = std::move(items);
  return e;
}
Expr str(std::string s) {
  Expr e;
  e.kind = Expr::Kind::String;
  e.setText(std::move(s));
  e.range = next();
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

class Eval : public ::testing::Test {
protected:
  Eval() : diags(sources) {
    std::string text;
    for (int i = 0; i < 400; ++i) text += "line " + std::to_string(i + 1) + "\n";
    sources.add("test.chitin", text);
    g_line = 1;
  }

  Value run(const Expr& e) { return evaluate(e, scope, diags); }

  /// Evaluates `e`, expects exactly one error, returns its message.
  std::string error(const Expr& e) {
    std::size_t before = diags.errorCount();
    Value v = run(e);
    EXPECT_TRUE(v.error);
    EXPECT_EQ(diags.errorCount(), before + 1);
    return diags.diagnostics().empty() ? "" : diags.diagnostics().back().message;
  }
  std::string firstNote() const {
    const auto& d = diags.diagnostics();
    return d.empty() || d.back().notes.empty() ? "" : d.back().notes[0].message;
  }

  SourceManager sources;
  DiagnosticEngine diags;
  Scope scope;
};

const Dimension kLength{1, 0, 0}, kTime{0, 0, 1}, kMass{0, 1, 0};

TEST_F(Eval, UnitsConvertToSI) {
  Value v = run(num(30, "deg"));
  EXPECT_NEAR(v.number, 0.5236, 1e-4);
  EXPECT_TRUE(v.dimension.dimensionless());
  EXPECT_FALSE(v.bare);

  v = run(num(4, "ms"));
  EXPECT_DOUBLE_EQ(v.number, 0.004);
  EXPECT_EQ(v.dimension, kTime);

  v = run(num(15, "g"));
  EXPECT_DOUBLE_EQ(v.number, 0.015);
  EXPECT_EQ(v.dimension, kMass);

  v = run(num(2, "cm"));
  EXPECT_DOUBLE_EQ(v.number, 0.02);
  EXPECT_EQ(v.str(), "0.02 m");
  EXPECT_FALSE(diags.hasErrors());
}

TEST_F(Eval, CompoundUnits) {
  Value v = run(bin('/', num(2, "m"), ref("s")));  // 2 m/s
  EXPECT_DOUBLE_EQ(v.number, 2);
  EXPECT_EQ(v.dimension.str(), "m/s");

  v = run(bin('/', num(9.81, "m"), bin('^', ref("s"), num(2))));  // 9.81 m/s^2
  EXPECT_DOUBLE_EQ(v.number, 9.81);
  EXPECT_EQ(v.dimension.str(), "m/s^2");

  v = run(bin('/', num(200, "N"), ref("m")));  // 200 N/m
  EXPECT_DOUBLE_EQ(v.number, 200);
  EXPECT_EQ(v.dimension.str(), "N/m");

  v = run(bin('/', bin('*', num(3, "N"), ref("s")), ref("m")));  // 3 N s/m
  EXPECT_EQ(v.dimension.str(), "N s/m");

  v = run(bin('*', num(5, "mN"), ref("mm")));  // 5 mN mm = 5e-6 Nm
  EXPECT_DOUBLE_EQ(v.number, 5e-6);
  EXPECT_EQ(v.dimension.str(), "Nm");

  v = run(num(2, "kHz"));
  EXPECT_DOUBLE_EQ(v.number, 2000);
  EXPECT_EQ(v.dimension.str(), "Hz");
  EXPECT_FALSE(diags.hasErrors());
}

TEST_F(Eval, BareNumbers) {
  Value v = run(num(0.001));
  EXPECT_TRUE(v.bare);
  v = run(bin('*', num(2), num(3)));
  EXPECT_TRUE(v.bare);
  EXPECT_DOUBLE_EQ(v.number, 6);
  // A bare number fits any dimension in + and -: 1 + 2 cm is 1.02 m.
  v = run(bin('+', num(1), num(2, "cm")));
  EXPECT_DOUBLE_EQ(v.number, 1.02);
  EXPECT_EQ(v.dimension, kLength);
  EXPECT_FALSE(v.bare);
  // A ratio of lengths is dimensionless but not bare.
  v = run(bin('/', num(2, "cm"), num(1, "cm")));
  EXPECT_TRUE(v.dimension.dimensionless());
  EXPECT_FALSE(v.bare);
  EXPECT_FALSE(diags.hasErrors());
}

TEST_F(Eval, DimensionErrors) {
  EXPECT_EQ(error(bin('+', num(1, "cm"), num(1, "s"))),
            "cannot add s to m: the dimensions differ");
  EXPECT_EQ(error(bin('-', num(1, "kg"), num(30, "deg"))),
            "cannot subtract dimensionless from kg: the dimensions differ");
  EXPECT_EQ(error(bin('^', num(2, "m"), num(0.5))),
            "a quantity in m can only be raised to a whole-number power");
  EXPECT_EQ(error(bin('^', num(2), num(1, "s"))), "an exponent must be dimensionless, not s");
  EXPECT_EQ(error(call("sin", {num(1, "m")})),
            "'sin' needs a dimensionless argument (an angle or a ratio), not m");
}

TEST_F(Eval, UnknownUnitSuggests) {
  EXPECT_EQ(error(num(3, "cmm")), "unknown unit 'cmm'");
  EXPECT_EQ(firstNote(), "did you mean 'cm'?");
  EXPECT_EQ(error(num(3, "kgg")), "unknown unit 'kgg'");
  EXPECT_EQ(firstNote(), "did you mean 'kg'?");
}

TEST_F(Eval, Arithmetic) {
  // 1 + 2 * 3 ^ 2 as the parser nests it: 1 + (2 * (3 ^ 2)) = 19
  EXPECT_DOUBLE_EQ(run(bin('+', num(1), bin('*', num(2), bin('^', num(3), num(2))))).number, 19);
  // (1 + 2) * 3 = 9; 2 ^ 3 ^ 2 right-assoc = 512; -2 ^ 2 as -(2^2) = -4
  EXPECT_DOUBLE_EQ(run(bin('*', bin('+', num(1), num(2)), num(3))).number, 9);
  EXPECT_DOUBLE_EQ(run(bin('^', num(2), bin('^', num(3), num(2)))).number, 512);
  EXPECT_DOUBLE_EQ(run(neg(bin('^', num(2), num(2)))).number, -4);
  EXPECT_DOUBLE_EQ(run(bin('-', bin('-', num(10), num(4)), num(3))).number, 3);
  EXPECT_DOUBLE_EQ(run(bin('/', bin('/', num(8), num(2)), num(2))).number, 2);
  Value v = run(bin('^', num(3, "cm"), num(2)));
  EXPECT_NEAR(v.number, 9e-4, 1e-15);
  EXPECT_EQ(v.dimension, (Dimension{2, 0, 0}));
  v = run(bin('^', ref("s"), num(-1)));
  EXPECT_EQ(v.dimension.str(), "Hz");
  EXPECT_DOUBLE_EQ(run(bin('^', num(2), num(0.5))).number, std::sqrt(2.0));
  v = run(neg(num(5, "ms")));
  EXPECT_DOUBLE_EQ(v.number, -0.005);
  EXPECT_EQ(v.dimension, kTime);
  EXPECT_FALSE(diags.hasErrors());
}

TEST_F(Eval, NonFiniteResults) {
  EXPECT_EQ(error(bin('/', num(1, "m"), num(0))), "division by zero");
  EXPECT_EQ(error(bin('/', num(1), bin('-', num(2, "s"), num(2, "s")))), "division by zero");
  EXPECT_EQ(error(bin('*', num(1e308), num(10))), "the result is not a finite number");
  EXPECT_EQ(error(bin('^', num(-8), num(1.0 / 3))), "the result is not a finite number");
  EXPECT_EQ(error(bin('^', num(0), num(-1))), "division by zero (zero raised to a negative power)");
  // An error inside a larger expression is reported once.
  EXPECT_EQ(error(bin('+', num(1), bin('*', num(2), bin('/', num(1), num(0))))), "division by zero");
}

TEST_F(Eval, Functions) {
  EXPECT_NEAR(run(call("sin", {num(30, "deg")})).number, 0.5, 1e-12);
  EXPECT_NEAR(run(call("cos", {num(60, "deg")})).number, 0.5, 1e-12);
  EXPECT_NEAR(run(call("tan", {num(45, "deg")})).number, 1.0, 1e-12);
  EXPECT_NEAR(run(call("asin", {num(1)})).number, M_PI / 2, 1e-12);
  EXPECT_NEAR(run(call("acos", {num(1)})).number, 0, 1e-12);
  EXPECT_NEAR(run(call("atan2", {num(1, "cm"), num(1, "cm")})).number, M_PI / 4, 1e-12);
  EXPECT_NEAR(run(call("atan2", {num(1), num(-1)})).number, 3 * M_PI / 4, 1e-12);
  Value v = run(call("sqrt", {bin('*', num(4, "m"), ref("m"))}));
  EXPECT_DOUBLE_EQ(v.number, 2);
  EXPECT_EQ(v.dimension, kLength);
  v = run(call("abs", {num(-3, "s")}));
  EXPECT_DOUBLE_EQ(v.number, 3);
  EXPECT_EQ(v.dimension, kTime);
  v = run(call("min", {num(3, "cm"), num(2, "cm"), num(1)}));
  EXPECT_DOUBLE_EQ(v.number, 0.02);
  EXPECT_EQ(v.dimension, kLength);
  EXPECT_DOUBLE_EQ(run(call("max", {num(3, "cm"), num(2, "cm")})).number, 0.03);

  v = run(call("rpy", {num(0), num(0), bin('*', num(-1), num(90, "deg"))}));
  ASSERT_EQ(v.kind, Value::Kind::Tuple);
  ASSERT_EQ(v.elements.size(), 3u);
  EXPECT_EQ(v.names(), (std::vector<std::string>{"roll", "pitch", "yaw"}));
  EXPECT_NEAR(v.elements[2].number, -M_PI / 2, 1e-12);
  EXPECT_FALSE(diags.hasErrors());
}

TEST_F(Eval, FunctionErrors) {
  EXPECT_EQ(error(call("sine", {num(1)})), "unknown function 'sine'");
  EXPECT_EQ(firstNote(), "did you mean 'sin'?");
  EXPECT_EQ(error(call("frobnicate", {num(1)})), "unknown function 'frobnicate'");
  EXPECT_NE(firstNote().find("'atan2'"), std::string::npos);
  EXPECT_EQ(error(call("atan2", {num(1)})), "function 'atan2' takes 2 arguments, but 1 was given");
  EXPECT_EQ(error(call("sin", {})), "function 'sin' takes 1 argument, but 0 were given");
  EXPECT_EQ(error(call("max", {})), "function 'max' takes at least 1 argument, but 0 were given");
  EXPECT_EQ(error(call("sqrt", {num(2, "m")})),
            "cannot take the square root of a quantity in m: its dimension has odd exponents");
  EXPECT_EQ(error(call("sqrt", {num(-1)})), "cannot take the square root of a negative number (-1)");
  EXPECT_EQ(error(call("asin", {num(2)})), "the argument of 'asin' must lie between -1 and 1, not 2");
  EXPECT_EQ(error(call("min", {num(1, "m"), num(1, "s")})),
            "the arguments of 'min' must have the same dimension: m and s");
  EXPECT_EQ(error(call("atan2", {num(1, "m"), num(1, "kg")})),
            "the arguments of 'atan2' must have the same dimension: m and kg");
  EXPECT_EQ(error(call("rpy", {num(0), num(1, "cm"), num(0)})),
            "the pitch angle of 'rpy' must be an angle, not m");
  EXPECT_EQ(error(call("abs", {str("x")})), "a string cannot be used in 'abs'");
}

TEST_F(Eval, Tuples) {
  Value v = run(bin('*', tup({num(1), num(2), num(0)}), num(6, "cm")));
  ASSERT_EQ(v.kind, Value::Kind::Tuple);
  EXPECT_EQ(v.str(), "(0.06 m, 0.12 m, 0 m)");
  v = run(bin('*', num(2), tup({num(1, "s"), num(2)}, {"a", "b"})));
  EXPECT_EQ(v.str(), "(a = 2 s, b = 4)");
  v = run(bin('+', tup({num(1), num(2)}), tup({num(3), num(4, "cm")})));
  EXPECT_EQ(v.str(), "(4, 2.04 m)");
  v = run(bin('/', tup({num(1, "m"), num(2, "m")}), num(2, "s")));
  EXPECT_EQ(v.str(), "(0.5 m/s, 1 m/s)");
  v = run(neg(tup({num(1), num(-2)})));
  EXPECT_EQ(v.str(), "(-1, 2)");
  EXPECT_FALSE(diags.hasErrors());

  EXPECT_EQ(error(bin('+', tup({num(1), num(2)}), tup({num(1), num(2), num(3)}))),
            "cannot add a 3-tuple to a 2-tuple: tuples must have the same length");
  EXPECT_EQ(error(bin('+', tup({num(1)}), num(1))), "cannot add a number to a 1-tuple");
  EXPECT_EQ(error(bin('*', tup({num(1)}), tup({num(1)}))), "cannot multiply two tuples");
  EXPECT_EQ(error(bin('/', num(1), tup({num(1)}))), "cannot divide by a 1-tuple");
  EXPECT_EQ(error(bin('+', tup({num(1, "m")}), tup({num(1, "s")}))),
            "cannot add s to m: the dimensions differ");
}

TEST_F(Eval, Identifiers) {
  Binding c;
  c.kind = Binding::Kind::Const;
  c.name = "COXA";
  c.value = Value::makeNumber(0.03, kLength);
  scope.define(c);

  Value v = run(bin('*', num(2), ref("COXA")));
  EXPECT_DOUBLE_EQ(v.number, 0.06);
  EXPECT_EQ(v.dimension, kLength);
  // A unit name alone is one of that unit.
  v = run(ref("ms"));
  EXPECT_DOUBLE_EQ(v.number, 0.001);
  EXPECT_EQ(v.dimension, kTime);
  // Anything else stays a reference, for later passes.
  Expr r = ref("uniform");
  v = run(r);
  ASSERT_EQ(v.kind, Value::Kind::Reference);
  EXPECT_EQ(v.path(), std::vector<std::string>{"uniform"});
  v = run(ref("robot1.leg1.segment1.Joint_Angle"));
  ASSERT_EQ(v.kind, Value::Kind::Reference);
  EXPECT_EQ(v.path().size(), 4u);
  EXPECT_EQ(v.segmentRanges().size(), 4u);
  EXPECT_EQ(run(ref("simplebot.*.femur")).kind, Value::Kind::Reference);
  // A parameter holding a reference is spliced into a dotted path.
  Binding p;
  p.kind = Binding::Kind::Parameter;
  p.name = "joint";
  p.value = run(ref("leftfront.femur"));
  scope.define(p);
  v = run(ref("joint.Joint_Angle"));
  ASSERT_EQ(v.kind, Value::Kind::Reference);
  EXPECT_EQ(v.path(), (std::vector<std::string>{"leftfront", "femur", "Joint_Angle"}));
  EXPECT_EQ(v.segmentRanges().size(), 3u);
  EXPECT_FALSE(diags.hasErrors());
  // A dotted path after a const holding a number is an error.
  EXPECT_EQ(error(ref("COXA.x")),
            "'COXA' is a constant holding a number (0.03 m), not a reference to an object: it has no 'x'");

  EXPECT_EQ(error(bin('*', num(2), ref("COXAA"))),
            "unknown name 'COXAA' in arithmetic: not a constant, template parameter or unit");
  EXPECT_EQ(firstNote(), "did you mean 'COXA'?");
  EXPECT_EQ(error(bin('+', ref("a.b"), num(1))), "'a.b' refers to an object; arithmetic needs numbers");
}

TEST_F(Eval, ListsStringsBools) {
  Expr l;
  l.kind = Expr::Kind::List;
  l.children = {ref("a.b"), ref("c")};
  Value v = run(l);
  EXPECT_EQ(v.kind, Value::Kind::List);
  EXPECT_EQ(v.str(), "a.b, c");
  EXPECT_EQ(run(str("SimplePD")).text(), "SimplePD");
  Expr b;
  b.kind = Expr::Kind::Bool;
  b.boolean = true;
  EXPECT_TRUE(run(b).boolean);
}

TEST(ScopeTest, LevelsAndSnapshots) {
  Scope top;
  Binding a;
  a.name = "A";
  a.value = Value::makeNumber(1);
  EXPECT_EQ(top.define(a), nullptr);
  EXPECT_NE(top.define(a), nullptr);  // same level: redefinition
  Scope snapshot = top;
  Scope inner = top.nested();
  a.value = Value::makeNumber(2);
  EXPECT_EQ(inner.define(a), nullptr);  // inner level may shadow
  EXPECT_DOUBLE_EQ(inner.lookup("A")->value.number, 2);
  EXPECT_DOUBLE_EQ(inner.lookupOuter("A")->value.number, 1);
  EXPECT_DOUBLE_EQ(top.lookup("A")->value.number, 1);
  Binding b;
  b.name = "B";
  top.define(b);
  EXPECT_NE(top.lookup("B"), nullptr);
  EXPECT_EQ(snapshot.lookup("B"), nullptr);  // copies do not see later definitions
  EXPECT_EQ(inner.lookup("B"), nullptr);
  EXPECT_EQ(top.names(), (std::vector<std::string>{"B", "A"}));
}

// A block of many consts: past Scope::kIndexFrom names a level looks names up
// through its hash index (40,000 consts used to take 34 s, quadratic in the
// count); snapshots keep their meaning.
TEST(ScopeTest, LargeLevelsAreIndexedAndSnapshotsStayApart) {
  constexpr int kNames = 40000;
  auto binding = [](const std::string& name, double value, Binding::Kind kind = Binding::Kind::Const) {
    Binding b;
    b.kind = kind;
    b.name = name;
    b.value = Value::makeNumber(value);
    return b;
  };
  Scope top;
  Scope snapshot;
  for (int i = 0; i < kNames; ++i) {
    EXPECT_EQ(top.define(binding("C" + std::to_string(i), i)), nullptr);
    if (i + 1 == static_cast<int>(Scope::kIndexFrom)) {
      EXPECT_FALSE(top.innermostIndexed());
    }
    if (i == kNames / 2) snapshot = top;
  }
  EXPECT_TRUE(top.innermostIndexed());
  for (int i : {0, 1, 17, kNames / 2, kNames - 1}) {
    const Binding* b = top.lookup("C" + std::to_string(i));
    ASSERT_NE(b, nullptr) << i;
    EXPECT_DOUBLE_EQ(b->value.number, i);
  }
  EXPECT_EQ(top.lookup("C40000"), nullptr);
  const Binding* again = top.define(binding("C123", -1));  // redefinition found through the index
  ASSERT_NE(again, nullptr);
  EXPECT_DOUBLE_EQ(again->value.number, 123);
  // The snapshot sees C0 .. C20000 only, and defines apart from the original.
  EXPECT_NE(snapshot.lookup("C20000"), nullptr);
  EXPECT_EQ(snapshot.lookup("C20001"), nullptr);
  EXPECT_EQ(snapshot.define(binding("C30000", -5)), nullptr);
  EXPECT_DOUBLE_EQ(snapshot.lookup("C30000")->value.number, -5);
  EXPECT_DOUBLE_EQ(top.lookup("C30000")->value.number, 30000);
  EXPECT_TRUE(snapshot.innermostIndexed());
  // A Pending name is found when nothing else is, and a Const of that name wins once defined.
  Scope inner = top.nested();
  inner.define(binding("P", 0, Binding::Kind::Pending));
  for (int i = 0; i < 100; ++i) inner.define(binding("I" + std::to_string(i), i));
  EXPECT_EQ(inner.lookup("P")->kind, Binding::Kind::Pending);
  EXPECT_EQ(inner.define(binding("P", 7)), nullptr);
  EXPECT_EQ(inner.lookup("P")->kind, Binding::Kind::Const);
  EXPECT_DOUBLE_EQ(inner.lookupOuter("C5")->value.number, 5);
  EXPECT_EQ(inner.lookupOuter("I5"), nullptr);
}

TEST(ScopeTest, FortyThousandConstsCheck) {
  std::string text;
  for (int i = 0; i < 40000; ++i)
    text += "const C" + std::to_string(i) + " = " + (i == 0 ? std::string("1") : "C" + std::to_string(i - 1) + " + 1") +
            ";\n";
  text += "ROBOT r { BODY b { mass = C39999 * 1 g; sphere = 1 cm; } }\n";
  testing::FrontEndRun run = testing::runText(text);
  ASSERT_TRUE(run.result) << run.rendered();
  EXPECT_FALSE(run.diags->hasErrors()) << run.rendered();
}

// ---- the evaluate_constants pass ----

class Constants : public Eval {};

TEST_F(Constants, ScopedAndEvaluated) {
  ast::File f;
  f.file = 0;
  f.statements.push_back(cnst("COXA", num(3, "cm")));
  f.statements.push_back(cnst("TWICE", bin('*', ref("COXA"), num(2))));
  f.statements.push_back(block("ROBOT", "r", {
      cnst("INNER", num(5, "ms")),
      prop("length", ref("TWICE")),
      block("LINK", "l", {prop("delay", ref("INNER")), prop("feature", ref("a.b"))}),
  }));
  f.statements.push_back(prop("late", ref("INNER")));  // not visible here: a reference
  evaluateConstants(f, diags);
  EXPECT_FALSE(diags.hasErrors());
  ASSERT_TRUE(f.statements[1].evaluated);
  EXPECT_DOUBLE_EQ(f.statements[1].evaluated->number, 0.06);
  const Statement& robot = f.statements[2];
  EXPECT_DOUBLE_EQ(robot.body[1].evaluated->number, 0.06);
  EXPECT_DOUBLE_EQ(robot.body[2].body[0].evaluated->number, 0.005);
  EXPECT_EQ(robot.body[2].body[1].evaluated->kind, Value::Kind::Reference);
  EXPECT_EQ(f.statements[3].evaluated->kind, Value::Kind::Reference);
}

TEST_F(Constants, Redefinition) {
  ast::File f;
  f.statements.push_back(cnst("A", num(1)));
  f.statements.push_back(cnst("A", num(2)));
  evaluateConstants(f, diags);
  ASSERT_EQ(diags.errorCount(), 1u);
  const Diagnostic& d = diags.diagnostics()[0];
  EXPECT_EQ(d.message, "redefinition of 'A' in the same block");
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_EQ(d.notes[0].message, "the previous definition is here");
  EXPECT_EQ(d.notes[0].range.line, f.statements[0].name_range.line);
}

TEST_F(Constants, ShadowingWarns) {
  ast::File f;
  f.statements.push_back(cnst("A", num(1)));
  f.statements.push_back(block("B", "b", {cnst("A", num(2)), prop("x", ref("A"))}));
  f.statements.push_back(prop("y", ref("A")));
  evaluateConstants(f, diags);
  EXPECT_FALSE(diags.hasErrors());
  EXPECT_EQ(diags.warningCount(), 1u);
  EXPECT_DOUBLE_EQ(f.statements[1].body[1].evaluated->number, 2);
  EXPECT_DOUBLE_EQ(f.statements[2].evaluated->number, 1);
}

TEST_F(Constants, UseBeforeDeclaration) {
  ast::File f;
  f.statements.push_back(prop("x", bin('*', ref("LATER"), num(2))));
  f.statements.push_back(block("B", "b", {prop("y", ref("LATER"))}));
  f.statements.push_back(cnst("LATER", num(1)));
  evaluateConstants(f, diags);
  ASSERT_EQ(diags.errorCount(), 2u);
  for (const Diagnostic& d : diags.diagnostics()) {
    EXPECT_EQ(d.message, "'LATER' is used before its declaration");
    ASSERT_EQ(d.notes.size(), 1u);
    EXPECT_EQ(d.notes[0].message, "'LATER' is declared here");
    EXPECT_EQ(d.notes[0].range.line, f.statements[2].name_range.line);
  }
  EXPECT_TRUE(f.statements[0].evaluated->error);
}

TEST_F(Constants, OuterConstBeatsLaterInnerOne) {
  ast::File f;
  f.statements.push_back(cnst("A", num(1)));
  f.statements.push_back(block("B", "b", {prop("x", ref("A")), cnst("A", num(2))}));
  evaluateConstants(f, diags);
  EXPECT_FALSE(diags.hasErrors());
  EXPECT_DOUBLE_EQ(f.statements[1].body[0].evaluated->number, 1);
}

TEST_F(Constants, TemplateBodiesAndArgumentsAreLeftAlone) {
  ast::File f;
  Statement t;
  t.kind = Statement::Kind::Template;
  t.name = "LEG";
  t.body.push_back(prop("x", bin('/', num(1), num(0))));
  f.statements.push_back(t);
  Statement i;
  i.kind = Statement::Kind::Instantiation;
  i.keyword = "LEG";
  i.name = "l";
  i.mutableArgs().push_back({"side", next(), bin('/', num(1), num(0))});
  f.statements.push_back(i);
  evaluateConstants(f, diags);
  EXPECT_FALSE(diags.hasErrors());
  EXPECT_FALSE(f.statements[0].body[0].evaluated);
}

}  // namespace
}  // namespace chitin

// ---- from source text, through the parser ----

namespace chitin {
namespace {

class FromSource : public ::testing::Test {
protected:
  FromSource() : diags(sources) {}

  Value eval(const std::string& text) {
    FileId id = sources.add("<expr>", text);
    std::optional<ast::Expr> e = parseExpression(id, sources, diags);
    EXPECT_TRUE(e) << text;
    if (!e) return Value::makeError();
    return evaluate(*e, Scope(), diags);
  }

  SourceManager sources;
  DiagnosticEngine diags;
};

TEST_F(FromSource, Precedence) {
  EXPECT_DOUBLE_EQ(eval("1 + 2 * 3 ^ 2").number, 19);
  EXPECT_DOUBLE_EQ(eval("(1 + 2) * 3").number, 9);
  EXPECT_DOUBLE_EQ(eval("10 - 4 - 3").number, 3);
  EXPECT_DOUBLE_EQ(eval("8 / 2 / 2").number, 2);
  EXPECT_DOUBLE_EQ(eval("2 ^ 3 ^ 2").number, 512);
  EXPECT_DOUBLE_EQ(eval("-2 ^ 2").number, -4);
  EXPECT_DOUBLE_EQ(eval("2 * -3").number, -6);
  EXPECT_FALSE(diags.hasErrors());
}

TEST_F(FromSource, UnitsAndFunctions) {
  EXPECT_NEAR(eval("30 deg").number, 0.5236, 1e-4);
  EXPECT_DOUBLE_EQ(eval("4 ms").number, 0.004);
  EXPECT_DOUBLE_EQ(eval("1.2kg").number, 1.2);
  Value v = eval("2 m/s");
  EXPECT_DOUBLE_EQ(v.number, 2);
  EXPECT_EQ(v.dimension.str(), "m/s");
  v = eval("9.81 m/s^2");
  EXPECT_DOUBLE_EQ(v.number, 9.81);
  EXPECT_EQ(v.dimension.str(), "m/s^2");
  EXPECT_EQ(eval("50 N/m").dimension.str(), "N/m");
  EXPECT_EQ(eval("(0, 0, 9 cm)").str(), "(0, 0, 0.09 m)");
  EXPECT_EQ(eval("rpy(0, 0, -1 * 90 deg)").names()[2], "yaw");
  EXPECT_NEAR(eval("sin(30 deg) + cos(60 deg)").number, 1.0, 1e-12);
  EXPECT_FALSE(diags.hasErrors());
}

TEST_F(FromSource, ErrorsPointAtTheSource) {
  eval("3 cmm");
  ASSERT_EQ(diags.errorCount(), 1u);
  const Diagnostic& d = diags.diagnostics()[0];
  EXPECT_EQ(d.message, "unknown unit 'cmm'");
  EXPECT_EQ(d.range.col, 3u);
  EXPECT_EQ(d.range.end_col, 6u);
  std::ostringstream out;
  diags.render(out, false);
  EXPECT_NE(out.str().find("<expr>:1:3: error: unknown unit 'cmm'"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("note: did you mean 'cm'?"), std::string::npos) << out.str();
}

}  // namespace
}  // namespace chitin
