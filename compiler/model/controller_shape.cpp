#include "model/controller_shape.h"

#include <algorithm>
#include <cmath>

#include "diagnostics/suggest.h"
#include "model/context.h"

namespace chitin::model {
namespace {

// What is wrong with `v` as a value of `s`, or "" if it fits; fills `out`.
std::string readShapeValue(const ShapeDeclaration& s, const Value& v, ShapeValue& out) {
  out.name = s.name;
  out.kind = s.kind;
  switch (s.kind) {
    case ShapeKind::Count:
      if (v.kind != Value::Kind::Number || !v.bare || v.number != std::round(v.number))
        return "'" + s.name + "' is a count: write a whole number without a unit, e.g. " + s.name + " = " +
               std::to_string(s.default_count) + ";";
      out.number = v.number;
      return "";
    case ShapeKind::Choice:
      if (v.kind != Value::Kind::Symbol) {
        std::string message = "'" + s.name + "' is one of " + quotedList(s.choices) + ", got " + v.str();
        if (v.kind == Value::Kind::String) message += " (write the name without quotes)";
        return message;
      }
      out.text = v.text();
      return "";
    case ShapeKind::List: {
      const bool cycles = s.unit == "cycle";
      std::vector<Value> parts = v.kind == Value::Kind::Tuple ? v.elements : std::vector<Value>{v};
      for (const Value& x : parts) {
        if (x.kind != Value::Kind::Number || (cycles && !x.bare))
          return "'" + s.name + "' is a list of " + (cycles ? "bare numbers in cycles" : "numbers") + ", e.g. " +
                 s.name + " = (0, 0.5, 0.5, 0);" + (cycles && x.kind == Value::Kind::Number ? " (a unit was written)" : "");
        out.list.push_back(x.number);
      }
      return "";
    }
  }
  return "";
}

}  // namespace

bool isShapeParameter(const std::vector<ShapeDeclaration>& shape, const std::string& name) {
  for (const ShapeDeclaration& s : shape)
    if (s.name == name) return true;
  return false;
}

std::vector<ShapeValue> stubShape(const Object& stub, const std::vector<ShapeDeclaration>& shape, Context* c) {
  std::vector<ShapeValue> out;
  for (const PropertySlot& slot : stub.properties) {
    if (!slot.parameter || !slot.valid || slot.stmt == nullptr || !slot.stmt->evaluated) continue;
    for (const ShapeDeclaration& s : shape) {
      if (s.name != slot.name()) continue;
      if (c != nullptr && c->overrides.count(stub.path + "." + s.name))
        c->error(stub, s.name, "'" + stub.path + "." + s.name + "' decides which ports the controller has: " +
                                   "it cannot be changed with --set; change it in the file");
      ShapeValue v;
      std::string problem = readShapeValue(s, slot.value(), v);
      const bool unknown_choice = problem.empty() && s.kind == ShapeKind::Choice &&
                                  std::find(s.choices.begin(), s.choices.end(), v.text) == s.choices.end();
      if (unknown_choice) problem = "unknown " + s.name + " '" + v.text + "'";
      if (problem.empty()) {
        out.push_back(std::move(v));
      } else if (c != nullptr) {
        Diagnostic& d = c->error(stub, s.name, "controller '" + stub.path + "': " + problem);
        if (unknown_choice) {
          if (auto best = nearest(v.text, s.choices)) d.note("did you mean '" + *best + "'?");
          d.note("known " + s.name + "s: " + quotedList(s.choices));
        }
      }
    }
  }
  return out;
}

}  // namespace chitin::model
