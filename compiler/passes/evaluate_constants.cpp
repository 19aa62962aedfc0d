#include "passes/evaluate_constants.h"

namespace chitin {
namespace {

void walk(std::vector<ast::Statement>& body, Scope scope, DiagnosticEngine& diags) {
  declarePendingConsts(body, scope);
  for (ast::Statement& st : body) {
    switch (st.kind) {
      case ast::Statement::Kind::Const: evaluateConstStatement(st, scope, diags); break;
      case ast::Statement::Kind::Property:
      case ast::Statement::Kind::Entry: evaluateValueStatement(st, scope, diags); break;
      case ast::Statement::Kind::Block: walk(st.body, scope.nested(), diags); break;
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

void evaluateConstStatement(ast::Statement& st, Scope& scope, DiagnosticEngine& diags) {
  Value v = evaluate(st.value, scope, diags);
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

void evaluateConstants(ast::File& file, DiagnosticEngine& diags) {
  walk(file.statements, Scope(), diags);
}

}  // namespace chitin
