#include "passes/evaluate_constants.h"

#include <set>

#include "diagnostics/suggest.h"

namespace chitin {
namespace {

using ConstOverrides = std::map<std::string, ConstOverride>;

/// `overrides` apply at the top level only (null below it); `used` collects the names they replaced.
void walk(std::vector<ast::Statement>& body, Scope scope, DiagnosticEngine& diags, const ConstOverrides* overrides,
          std::set<std::string>& used) {
  declarePendingConsts(body, scope);
  for (ast::Statement& st : body) {
    switch (st.kind) {
      case ast::Statement::Kind::Const: {
        const auto it = overrides ? overrides->find(st.name) : ConstOverrides::const_iterator{};
        const bool replaced = overrides && it != overrides->end();
        if (replaced) used.insert(st.name);
        evaluateConstStatement(st, scope, diags, replaced ? &it->second.value : nullptr);
        break;
      }
      case ast::Statement::Kind::Property:
      case ast::Statement::Kind::Entry: evaluateValueStatement(st, scope, diags); break;
      case ast::Statement::Kind::Block: walk(st.body, scope.nested(), diags, nullptr, used); break;
      case ast::Statement::Kind::Template:       // evaluated per instance
      case ast::Statement::Kind::Instantiation:  // arguments: instantiate_templates
      case ast::Statement::Kind::Include:        // gone after expand_includes
        break;
    }
  }
}

}  // namespace

void declarePendingConsts(const std::vector<ast::Statement>& body, Scope& scope) {
  for (const ast::Statement& st : body) {
    if (st.kind != ast::Statement::Kind::Const) continue;
    Binding pending;
    pending.kind = Binding::Kind::Pending;
    pending.name = st.name;
    pending.declared_at = st.name_range;
    scope.define(std::move(pending));
  }
}

void evaluateConstStatement(ast::Statement& st, Scope& scope, DiagnosticEngine& diags, const Value* replacement) {
  Value v = replacement ? *replacement : evaluate(st.value, scope, diags);
  st.evaluated = v;
  Binding b;
  b.kind = Binding::Kind::Const;
  b.name = st.name;
  b.value = std::move(v);
  b.declared_at = st.name_range;
  const Binding* outer = scope.lookupOuter(st.name);
  if (const Binding* previous = scope.define(std::move(b))) {
    diags.error(st.name_range, "redefinition of '" + st.name + "' in the same block")
        .note(std::string("the previous ") +
                  (previous->kind == Binding::Kind::Parameter ? "template parameter" : "definition") +
                  " is here",
              previous->declared_at);
  } else if (outer != nullptr) {
    diags.warning(st.name_range, "const '" + st.name + "' hides a " +
                                     (outer->kind == Binding::Kind::Parameter ? "template parameter"
                                                                              : "const") +
                                     " of the same name from an enclosing block")
        .note("the hidden one is declared here", outer->declared_at);
  }
}

void evaluateValueStatement(ast::Statement& st, const Scope& scope, DiagnosticEngine& diags) {
  st.evaluated = evaluate(st.value, scope, diags);
  st.value.releaseParts();
}

void evaluateConstants(ast::File& file, DiagnosticEngine& diags, const ConstOverrides* overrides) {
  std::set<std::string> used;
  walk(file.statements, Scope(), diags, overrides, used);
  if (overrides == nullptr) return;
  std::vector<std::string> consts;
  for (const ast::Statement& st : file.statements)
    if (st.kind == ast::Statement::Kind::Const) consts.push_back(st.name);
  for (const auto& [name, o] : *overrides) {
    if (used.count(name)) continue;
    Diagnostic& d = diags.error(o.range, "--set '" + name + "' names no const of the file's top level (and a "
                                         "parameter's path has a dot: OBJECT.property)");
    if (auto best = nearest(name, consts)) d.note("did you mean '" + *best + "'?");
  }
}

}  // namespace chitin
