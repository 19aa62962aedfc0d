#include "chitin/controller.h"

#include <cmath>

namespace chitin {

const char* portKindName(PortKind kind) {
  switch (kind) {
    case PortKind::Parameter: return "parameter";
    case PortKind::Input: return "input";
    case PortKind::Output: return "output";
  }
  return "input";
}

Declarations& Declarations::add(PortDeclaration port) {
  if (port.name.empty()) throw std::invalid_argument("a controller port needs a name");
  if (!port.value) throw std::invalid_argument("port '" + port.name + "' is bound to a null pointer");
  if (find(port.name) || findFile(port.name))
    throw std::invalid_argument("port '" + port.name + "' is declared twice (names must be unique across "
                                "parameters, inputs and outputs)");
  ports_.push_back(std::move(port));
  return *this;
}

Declarations& Declarations::fileParameter(std::string name, std::string& value, std::string doc) {
  if (name.empty()) throw std::invalid_argument("a file parameter needs a name");
  if (find(name) || findFile(name))
    throw std::invalid_argument("port '" + name + "' is declared twice (names must be unique across "
                                "parameters, inputs and outputs)");
  files_.push_back({std::move(name), &value, std::move(doc)});
  return *this;
}

const FileParameterDeclaration* Declarations::findFile(std::string_view name) const {
  for (const FileParameterDeclaration& f : files_)
    if (f.name == name) return &f;
  return nullptr;
}

Declarations& Declarations::parameter(std::string name, double& value, double default_value, std::string unit,
                                      std::string doc) {
  value = default_value;
  return add({PortKind::Parameter, std::move(name), &value, default_value, std::move(unit), std::move(doc), false,
              nullptr});
}

Declarations& Declarations::input(std::string name, double& value, std::string unit, std::string doc) {
  return add({PortKind::Input, std::move(name), &value, 0, std::move(unit), std::move(doc), false, nullptr});
}

Declarations& Declarations::optionalInput(std::string name, double& value, bool& connected, std::string unit,
                                          std::string doc) {
  connected = false;
  return add({PortKind::Input, std::move(name), &value, 0, std::move(unit), std::move(doc), true, &connected});
}

Declarations& Declarations::output(std::string name, double& value, std::string unit, std::string doc) {
  return add({PortKind::Output, std::move(name), &value, 0, std::move(unit), std::move(doc), false, nullptr});
}

Declarations& Declarations::input3(const std::string& name, std::array<double, 3>& value, const std::string& unit,
                                   const std::string& doc) {
  static const char* const axes[] = {".x", ".y", ".z"};
  for (int i = 0; i < 3; ++i) input(name + axes[i], value[static_cast<std::size_t>(i)], unit, doc);
  return *this;
}

Declarations& Declarations::output3(const std::string& name, std::array<double, 3>& value, const std::string& unit,
                                    const std::string& doc) {
  static const char* const axes[] = {".x", ".y", ".z"};
  for (int i = 0; i < 3; ++i) output(name + axes[i], value[static_cast<std::size_t>(i)], unit, doc);
  return *this;
}

const PortDeclaration* Declarations::find(std::string_view name) const {
  for (const PortDeclaration& p : ports_)
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<std::string> Declarations::names(PortKind kind) const {
  std::vector<std::string> out;
  for (const PortDeclaration& p : ports_)
    if (p.kind == kind) out.push_back(p.name);
  return out;
}

// ---- shape parameters ----

const char* shapeKindName(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::Count: return "whole number";
    case ShapeKind::Choice: return "name";
    case ShapeKind::List: return "list of numbers";
  }
  return "whole number";
}

ShapeDeclarations& ShapeDeclarations::add(ShapeDeclaration shape) {
  if (shape.name.empty()) throw std::invalid_argument("a shape parameter needs a name");
  if (find(shape.name)) throw std::invalid_argument("shape parameter '" + shape.name + "' is declared twice");
  shapes_.push_back(std::move(shape));
  return *this;
}

ShapeDeclarations& ShapeDeclarations::count(std::string name, int& value, int default_value, int minimum, int maximum,
                                            std::string doc) {
  value = default_value;
  ShapeDeclaration s;
  s.kind = ShapeKind::Count;
  s.name = std::move(name);
  s.doc = std::move(doc);
  s.count = &value;
  s.default_count = default_value;
  s.minimum = minimum;
  s.maximum = maximum;
  return add(std::move(s));
}

ShapeDeclarations& ShapeDeclarations::choice(std::string name, std::string& value, std::vector<std::string> choices,
                                             std::string doc) {
  value.clear();
  ShapeDeclaration s;
  s.kind = ShapeKind::Choice;
  s.name = std::move(name);
  s.doc = std::move(doc);
  s.choice = &value;
  s.choices = std::move(choices);
  return add(std::move(s));
}

ShapeDeclarations& ShapeDeclarations::list(std::string name, std::vector<double>& value, std::string unit,
                                           std::string doc) {
  value.clear();
  ShapeDeclaration s;
  s.kind = ShapeKind::List;
  s.name = std::move(name);
  s.doc = std::move(doc);
  s.list = &value;
  s.unit = std::move(unit);
  return add(std::move(s));
}

const ShapeDeclaration* ShapeDeclarations::find(std::string_view name) const {
  for (const ShapeDeclaration& s : shapes_)
    if (s.name == name) return &s;
  return nullptr;
}

void ShapeDeclarations::apply(const ShapeValue& v) const {
  const ShapeDeclaration* s = find(v.name);
  if (s == nullptr) throw ShapeError(v.name, "the class has no shape parameter '" + v.name + "'");
  if (s->kind != v.kind)
    throw ShapeError(v.name, "'" + v.name + "' is a " + shapeKindName(s->kind) + ", got a " + shapeKindName(v.kind));
  switch (s->kind) {
    case ShapeKind::Count:
      if (v.number != std::round(v.number) || v.number < s->minimum || v.number > s->maximum)
        throw ShapeError(v.name, "'" + v.name + "' must be a whole number from " + std::to_string(s->minimum) + " to " +
                                     std::to_string(s->maximum));
      *s->count = static_cast<int>(v.number);
      return;
    case ShapeKind::Choice: {
      bool known = false;
      std::string all;
      for (const std::string& c : s->choices) {
        known = known || c == v.text;
        all += (all.empty() ? "" : ", ") + c;
      }
      if (!known) throw ShapeError(v.name, "unknown " + v.name + " '" + v.text + "' (known: " + all + ")");
      *s->choice = v.text;
      return;
    }
    case ShapeKind::List: *s->list = v.list; return;
  }
}

void declareShaped(Controller& controller, const std::vector<ShapeValue>& shape, Declarations& d) {
  ShapeDeclarations s;
  controller.declareShape(s);
  for (const ShapeValue& v : shape) s.apply(v);
  controller.declare(d);
}

}  // namespace chitin
