#include "chitin/controller.h"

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

}  // namespace chitin
