// bind_names: the namespace tree, on hand-built ASTs.
#include <gtest/gtest.h>

#include "frontend_test_support.h"
#include "passes/bind_names.h"

namespace chitin {
namespace {

using namespace chitin::testing;

TEST(BindNames, BuildsTheTreeInDeclarationOrder) {
  HandBuilt h;
  h.ast.statements.push_back(block("ROBOT", "bot",
                                   {block("BODY", "torso", {prop("mass", num(1, Dimension::mass1()), 2)}, 2),
                                    block("CHAIN", "leg", {block("LINK", "a", {}, 4), block("LINK", "b", {}, 5)}, 3),
                                    prop("base", ref("free"), 6)},
                                   1));
  h.ast.statements.push_back(block("EXPERIMENT", "run", {}, 8));
  bindNames(h.ast, h.names, h.diags);
  EXPECT_FALSE(h.diags.hasErrors());

  ASSERT_EQ(h.names.root().children.size(), 2u);
  const Object* bot = h.names.find("bot");
  ASSERT_NE(bot, nullptr);
  EXPECT_EQ(bot->kind, "ROBOT");
  ASSERT_EQ(bot->children.size(), 2u);
  EXPECT_EQ(bot->children[0]->name, "torso");
  EXPECT_EQ(bot->children[1]->name, "leg");
  ASSERT_NE(bot->property("base"), nullptr);
  EXPECT_EQ(bot->property("base")->value().path()[0], "free");

  const Object* b = h.names.find("bot.leg.b");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->path, "bot.leg.b");
  EXPECT_EQ(b->parent, h.names.find("bot.leg"));
  EXPECT_EQ(b->decl->name, "b");
  EXPECT_EQ(h.names.find("bot.leg.c"), nullptr);
  EXPECT_EQ(h.names.find("bot.torso.mass"), nullptr);  // properties are not objects

  // Pre-order, declaration order.
  std::vector<std::string> order;
  for (const Object* o : h.names.objects()) order.push_back(o->path);
  EXPECT_EQ(order, (std::vector<std::string>{"bot", "bot.torso", "bot.leg", "bot.leg.a", "bot.leg.b", "run"}));
}

TEST(BindNames, DuplicateNameInOneScopeIsAnError) {
  HandBuilt h;
  h.ast.statements.push_back(block("ROBOT", "bot", {block("BODY", "base", {}, 2), block("BODY", "base", {}, 3)}, 1));
  bindNames(h.ast, h.names, h.diags);
  ASSERT_EQ(h.diags.errorCount(), 1u);
  const Diagnostic& d = h.diags.diagnostics()[0];
  EXPECT_EQ(d.message, "redefinition of 'base' in ROBOT 'bot'");
  EXPECT_EQ(d.range.line, 3u);
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_EQ(d.notes[0].message, "previous definition is here");
  EXPECT_EQ(d.notes[0].range.line, 2u);
}

// Past a few properties or children, lookups go through an index (bind_names.h):
// it must find the same slots, report the same duplicates, and keep a block of
// many thousand properties from taking quadratic time.
TEST(BindNames, ManyPropertiesAndChildrenAreIndexed) {
  HandBuilt h;
  std::vector<ast::Statement> body;
  const int n = 20000;
  for (int i = 0; i < n; ++i) body.push_back(prop("p" + std::to_string(i), num(i), 2 + i));
  for (int i = 0; i < 40; ++i) body.push_back(block("BODY", "b" + std::to_string(i), {}, 2 + n + i));
  body.push_back(prop("p17", num(-1), 2 + n + 40));     // a duplicate property, found through the index
  body.push_back(block("BODY", "p3", {}, 2 + n + 41));  // an object named like a property
  body.push_back(prop("b30", num(-2), 2 + n + 42));     // a property named like an object
  h.ast.statements.push_back(block("ROBOT", "bot", std::move(body), 1));
  bindNames(h.ast, h.names, h.diags);

  const Object* bot = h.names.find("bot");
  ASSERT_NE(bot, nullptr);
  ASSERT_EQ(bot->properties.size(), static_cast<std::size_t>(n + 1));  // and b30
  for (int i : {0, 15, 16, 17, 12345, n - 1}) {
    const PropertySlot* p = bot->property("p" + std::to_string(i));
    ASSERT_NE(p, nullptr) << i;
    EXPECT_EQ(p->value().number, i);
  }
  EXPECT_EQ(bot->property("p" + std::to_string(n)), nullptr);
  EXPECT_EQ(bot->child("b39"), h.names.find("bot.b39"));
  ASSERT_EQ(h.diags.errorCount(), 1u);
  EXPECT_EQ(h.diags.diagnostics()[0].message, "duplicate property 'p17' in ROBOT 'bot'");
  EXPECT_EQ(h.diags.diagnostics()[0].notes[0].range.line, 19u);
  // Children and properties are separate namespaces, indexed or not.
  EXPECT_NE(bot->child("p3"), nullptr);
  EXPECT_EQ(bot->property("p3")->value().number, 3);
  EXPECT_NE(bot->child("b30"), nullptr);
  EXPECT_EQ(bot->property("b30")->value().number, -2);
}

TEST(BindNames, SameNameInDifferentScopesIsFine) {
  HandBuilt h;
  h.ast.statements.push_back(block("ROBOT", "a", {block("CHAIN", "leg", {block("LINK", "knee", {}, 3)}, 2)}, 1));
  h.ast.statements.push_back(block("ROBOT", "b", {block("CHAIN", "leg", {block("LINK", "knee", {}, 6)}, 5)}, 4));
  bindNames(h.ast, h.names, h.diags);
  EXPECT_FALSE(h.diags.hasErrors());
  EXPECT_NE(h.names.find("a.leg.knee"), nullptr);
  EXPECT_NE(h.names.find("b.leg.knee"), nullptr);
}

TEST(BindNames, DuplicatePropertyIsAnError) {
  HandBuilt h;
  h.ast.statements.push_back(block(
      "ROBOT", "bot", {block("BODY", "base", {prop("mass", bare(1), 3), prop("mass", bare(2), 4)}, 2)}, 1));
  bindNames(h.ast, h.names, h.diags);
  ASSERT_EQ(h.diags.errorCount(), 1u);
  const Diagnostic& d = h.diags.diagnostics()[0];
  EXPECT_EQ(d.message, "duplicate property 'mass' in BODY 'bot.base'");
  EXPECT_EQ(d.range.line, 4u);
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_EQ(d.notes[0].message, "previous definition is here");
  EXPECT_EQ(d.notes[0].range.line, 3u);
  EXPECT_EQ(h.names.find("bot.base")->property("mass")->value().number, 1);  // the first one stays
}

// `BODY base` beside the ROBOT property `base = fixed;`: both are kept.
TEST(BindNames, PropertyAndBlockMayShareAName) {
  HandBuilt h;
  h.ast.statements.push_back(block("ROBOT", "bot", {prop("base", bare(1), 2), block("BODY", "base", {}, 3)}, 1));
  bindNames(h.ast, h.names, h.diags);
  EXPECT_FALSE(h.diags.hasErrors());
  const Object* bot = h.names.find("bot");
  ASSERT_NE(bot, nullptr);
  EXPECT_EQ(bot->child("base"), h.names.find("bot.base"));
  ASSERT_NE(bot->property("base"), nullptr);
  EXPECT_EQ(bot->property("base")->value().number, 1);
}

TEST(BindNames, EntriesAndSkippedStatements) {
  HandBuilt h;
  ast::Statement entry;
  entry.kind = ast::Statement::Kind::Entry;
  entry.evaluated = ref("bot.c.kp");
  ast::Statement konst;
  konst.kind = ast::Statement::Kind::Const;
  konst.name = "K";
  ast::Statement templ;
  templ.kind = ast::Statement::Kind::Template;
  templ.name = "LEG";
  templ.body.push_back(block("LINK", "x", {}, 9));
  h.ast.statements.push_back(konst);
  h.ast.statements.push_back(templ);
  h.ast.statements.push_back(block("EXPERIMENT", "e", {block("PANEL", "p", {entry}, 2)}, 1));
  bindNames(h.ast, h.names, h.diags);
  EXPECT_FALSE(h.diags.hasErrors());
  EXPECT_EQ(h.names.objects().size(), 2u);
  EXPECT_EQ(h.names.find("e.p")->entries.size(), 1u);
}

TEST(BindNames, DiagnosticsInsideTemplateInstancesCarryInstantiationNotes) {
  HandBuilt h;
  ast::Statement leg = block("CHAIN", "lf", {block("LINK", "knee", {}, 3), block("LINK", "knee", {}, 4)}, 8);
  leg.setInstantiation({at(8, 3, 3)}, {"LEG"});
  h.ast.statements.push_back(block("ROBOT", "bot", {leg}, 7));
  bindNames(h.ast, h.names, h.diags);
  ASSERT_EQ(h.diags.errorCount(), 1u);
  const Diagnostic& d = h.diags.diagnostics()[0];
  EXPECT_EQ(d.message, "redefinition of 'knee' in CHAIN 'bot.lf'");
  // Context notes come first (DiagnosticEngine::pushContext), then the pass's own.
  ASSERT_EQ(d.notes.size(), 2u);
  EXPECT_EQ(d.notes[0].message, "in instantiation of template 'LEG' here");
  EXPECT_EQ(d.notes[0].range.line, 8u);
  EXPECT_EQ(d.notes[1].message, "previous definition is here");
}

TEST(BindNames, NestedInstancesListEveryInstantiationSite) {
  HandBuilt h;
  ast::Statement inner = block("LINK", "toe", {prop("mass", bare(1), 3), prop("mass", bare(1), 4)}, 20);
  inner.setInstantiation({at(10), at(20)}, {"LEG", "FOOT"});
  ast::Statement outer = block("CHAIN", "lf", {inner}, 10);
  outer.setInstantiation({at(10)}, {"LEG"});
  h.ast.statements.push_back(block("ROBOT", "bot", {outer}, 9));
  bindNames(h.ast, h.names, h.diags);
  ASSERT_EQ(h.diags.errorCount(), 1u);
  const auto& notes = h.diags.diagnostics()[0].notes;
  ASSERT_EQ(notes.size(), 3u);
  // Innermost first.
  EXPECT_EQ(notes[0].message, "in instantiation of template 'FOOT' here");
  EXPECT_EQ(notes[0].range.line, 20u);
  EXPECT_EQ(notes[1].message, "in instantiation of template 'LEG' here");
  EXPECT_EQ(notes[1].range.line, 10u);
  EXPECT_EQ(notes[2].message, "previous definition is here");
}

}  // namespace
}  // namespace chitin
