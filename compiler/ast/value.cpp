#include "ast/value.h"

#include <algorithm>
#include <cstdio>

namespace chitin {

namespace {

std::int8_t clampExponent(int e) {
  // Exponents beyond int8 never come from real quantities; the evaluator rejects
  // them before they get here, so clamping only keeps the arithmetic defined.
  if (e > 127) return 127;
  if (e < -127) return -127;
  return static_cast<std::int8_t>(e);
}

Dimension dim(int l, int m, int t) {
  Dimension d;
  d.length = clampExponent(l);
  d.mass = clampExponent(m);
  d.time = clampExponent(t);
  return d;
}

void appendFactor(std::string& out, const char* symbol, int exponent) {
  if (exponent == 0) return;
  if (!out.empty()) out += ' ';
  out += symbol;
  if (exponent != 1) out += "^" + std::to_string(exponent);
}

std::string formatNumber(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  std::string s = buffer;
  if (s == "-0") s = "0";
  return s;
}

std::string quoteString(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default: out += c;
    }
  }
  out += '"';
  return out;
}

}  // namespace

Dimension Dimension::operator*(const Dimension& o) const {
  return dim(length + o.length, mass + o.mass, time + o.time);
}

Dimension Dimension::operator/(const Dimension& o) const {
  return dim(length - o.length, mass - o.mass, time - o.time);
}

Dimension Dimension::pow(int exponent) const {
  return dim(length * exponent, mass * exponent, time * exponent);
}

std::string Dimension::str() const {
  struct Named {
    int l, m, t;
    const char* name;
  };
  // Torque and energy share kg m^2 s^-2; chitin calls it Nm (the unit people
  // write for joint torques).
  static const Named kNamed[] = {
      {1, 0, 0, "m"},      {0, 1, 0, "kg"},      {0, 0, 1, "s"},       {1, 1, -2, "N"},
      {2, 1, -2, "Nm"},    {-1, 1, -2, "Pa"},    {0, 0, -1, "Hz"},     {1, 0, -1, "m/s"},
      {1, 0, -2, "m/s^2"}, {0, 1, -2, "N/m"},    {0, 1, -1, "N s/m"},  {2, 1, 0, "kg m^2"},
      {2, 0, 0, "m^2"},    {3, 0, 0, "m^3"},     {2, 1, -1, "Nm s"},   {-3, 1, 0, "kg/m^3"},
  };
  if (dimensionless()) return "1";
  for (const Named& n : kNamed) {
    if (n.l == length && n.m == mass && n.t == time) return n.name;
  }
  std::string out;
  appendFactor(out, "kg", mass);
  appendFactor(out, "m", length);
  appendFactor(out, "s", time);
  return out;
}

Value Value::makeNumber(double v, Dimension d, SourceRange r) {
  Value out;
  out.kind = Kind::Number;
  out.number = v;
  out.dimension = d;
  out.range = r;
  return out;
}

Value Value::makeString(std::string s, SourceRange r) {
  Value out;
  out.kind = Kind::String;
  out.mutableText() = std::move(s);
  out.range = r;
  return out;
}

Value Value::makeBool(bool b, SourceRange r) {
  Value out;
  out.kind = Kind::Bool;
  out.boolean = b;
  out.range = r;
  return out;
}

Value Value::makeSymbol(std::string s, SourceRange r) {
  Value out;
  out.kind = Kind::Symbol;
  out.mutableText() = std::move(s);
  out.range = r;
  return out;
}

Value Value::makeReference(std::vector<std::string> path, std::vector<SourceRange> segments,
                           SourceRange r) {
  Value out;
  out.kind = Kind::Reference;
  out.mutablePath() = std::move(path);
  out.mutableSegmentRanges() = std::move(segments);
  out.range = r;
  return out;
}

Value Value::makeTuple(std::vector<Value> elements, std::vector<std::string> names, SourceRange r) {
  Value out;
  out.kind = Kind::Tuple;
  out.elements = std::move(elements);
  // Positional tuples (most of them) keep no names at all.
  if (std::any_of(names.begin(), names.end(), [](const std::string& n) { return !n.empty(); })) {
    names.resize(out.elements.size());
    out.mutableNames() = std::move(names);
  }
  out.range = r;
  for (const Value& e : out.elements) out.error = out.error || e.error;
  return out;
}

Value Value::makeList(std::vector<Value> elements, SourceRange r) {
  Value out;
  out.kind = Kind::List;
  out.elements = std::move(elements);
  out.range = r;
  for (const Value& e : out.elements) out.error = out.error || e.error;
  return out;
}

Value Value::makeError(SourceRange r) {
  Value out;
  out.kind = Kind::Number;
  out.error = true;
  out.bare = true;
  out.range = r;
  return out;
}

std::string Value::str() const {
  switch (kind) {
    case Kind::Number: {
      std::string s = formatNumber(number);
      if (!dimension.dimensionless()) s += " " + dimension.str();
      return s;
    }
    case Kind::String: return quoteString(text());
    case Kind::Bool: return boolean ? "true" : "false";
    case Kind::Symbol: return text();
    case Kind::Reference: {
      std::string s;
      for (std::size_t i = 0; i < path().size(); ++i) {
        if (i > 0) s += '.';
        s += path()[i];
      }
      return s;
    }
    case Kind::Tuple: {
      std::string s = "(";
      for (std::size_t i = 0; i < elements.size(); ++i) {
        if (i > 0) s += ", ";
        if (i < names().size() && !names()[i].empty()) s += names()[i] + " = ";
        s += elements[i].str();
      }
      return s + ")";
    }
    case Kind::List: {
      std::string s;
      for (std::size_t i = 0; i < elements.size(); ++i) {
        if (i > 0) s += ", ";
        s += elements[i].str();
      }
      return s;
    }
  }
  return "?";
}

std::string Value::kindName() const {
  switch (kind) {
    case Kind::Number: return "number";
    case Kind::String: return "string";
    case Kind::Bool: return "boolean";
    case Kind::Symbol: return "name";
    case Kind::Reference: return "reference";
    case Kind::Tuple: return std::to_string(elements.size()) + "-tuple";
    case Kind::List: return "list";
  }
  return "value";
}

}  // namespace chitin
