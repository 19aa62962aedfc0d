#include "passes/evaluate_expression.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "diagnostics/suggest.h"
#include "units/units.h"

namespace chitin {

// ---------------------------------------------------------------- Scope

// A level's bindings in definition order (a deque: pointers to them stay
// valid), and past kIndexFrom bindings, name -> their positions, ascending.
struct Scope::Level {
  std::deque<Binding> bindings;
  std::unordered_map<std::string_view, std::vector<std::uint32_t>> index;  // keys view bindings' names
  bool indexed = false;

  void noteLast() {
    if (!indexed && bindings.size() <= kIndexFrom) return;
    if (!indexed) {
      indexed = true;
      for (std::size_t i = 0; i < bindings.size(); ++i)
        index[bindings[i].name].push_back(static_cast<std::uint32_t>(i));
      return;
    }
    index[bindings.back().name].push_back(static_cast<std::uint32_t>(bindings.size() - 1));
  }

  /// Among the first `count` bindings, newest first: the Const or Parameter
  /// `name` into `found`, and the newest Pending one into `pending` (if still null).
  void find(std::size_t count, std::string_view name, const Binding*& found, const Binding*& pending) const {
    auto consider = [&](const Binding& b) {
      if (b.kind != Binding::Kind::Pending) {
        found = &b;
        return true;
      }
      if (pending == nullptr) pending = &b;
      return false;
    };
    if (indexed) {
      auto it = index.find(name);
      if (it == index.end()) return;
      for (auto i = it->second.rbegin(); i != it->second.rend(); ++i)
        if (*i < count && consider(bindings[*i])) return;
      return;
    }
    for (std::size_t i = count; i-- > 0;)
      if (bindings[i].name == name && consider(bindings[i])) return;
  }
};

struct Scope::Frame {
  std::shared_ptr<Level> level;  // may be null: an enclosing block without definitions
  std::size_t count = 0;
  std::shared_ptr<const Frame> outer;
};

Scope Scope::nested() const {
  Scope inner;
  inner.outer_ = std::make_shared<const Frame>(Frame{level_, count_, outer_});
  inner.depth_ = depth_ + 1;
  return inner;
}

const Binding* Scope::define(Binding binding) {
  if (binding.kind != Binding::Kind::Pending && level_) {
    const Binding* found = nullptr;
    const Binding* pending = nullptr;
    level_->find(count_, binding.name, found, pending);
    if (found != nullptr) return found;
  }
  if (!level_) {
    level_ = std::make_shared<Level>();
  } else if (level_->bindings.size() != count_) {
    // Another copy of this scope defined here after the copy was taken: the
    // rest of the level is not ours to see, so this scope goes on with its own.
    auto own = std::make_shared<Level>();
    for (std::size_t i = 0; i < count_; ++i) {
      own->bindings.push_back(level_->bindings[i]);
      own->noteLast();
    }
    level_ = std::move(own);
  }
  level_->bindings.push_back(std::move(binding));
  level_->noteLast();
  ++count_;
  return nullptr;
}

const Binding* Scope::lookup(std::string_view name) const {
  const Binding* found = nullptr;
  const Binding* pending = nullptr;
  if (level_) level_->find(count_, name, found, pending);
  for (const Frame* f = outer_.get(); f != nullptr && found == nullptr; f = f->outer.get())
    if (f->level) f->level->find(f->count, name, found, pending);
  return found != nullptr ? found : pending;
}

const Binding* Scope::lookupOuter(std::string_view name) const {
  const Binding* found = nullptr;
  const Binding* pending = nullptr;  // ignored
  for (const Frame* f = outer_.get(); f != nullptr && found == nullptr; f = f->outer.get())
    if (f->level) f->level->find(f->count, name, found, pending);
  return found;
}

bool Scope::innermostIndexed() const { return level_ && level_->indexed; }

std::vector<std::string> Scope::names() const {
  std::vector<std::string> out;
  std::unordered_set<std::string_view> seen;
  auto collect = [&](const Level* level, std::size_t count) {
    for (std::size_t i = count; level != nullptr && i-- > 0;) {
      const Binding& b = level->bindings[i];
      if (b.kind != Binding::Kind::Pending && seen.insert(b.name).second) out.push_back(b.name);
    }
  };
  collect(level_.get(), count_);
  for (const Frame* f = outer_.get(); f != nullptr; f = f->outer.get()) collect(f->level.get(), f->count);
  return out;
}

// ---------------------------------------------------------------- evaluation

namespace {

constexpr int kMaxExprDepth = 2000;  // above the parser's own limit (parse/limits.h)

struct Function {
  const char* name;
  std::size_t min_args;
  std::size_t max_args;  // 0: no upper limit
};

const Function kFunctions[] = {
    {"sin", 1, 1},  {"cos", 1, 1},  {"tan", 1, 1},   {"asin", 1, 1}, {"acos", 1, 1},
    {"atan", 1, 1}, {"atan2", 2, 2}, {"sqrt", 1, 1}, {"abs", 1, 1},  {"min", 1, 0},
    {"max", 1, 0},  {"rpy", 3, 3},
};

std::string dimText(const Dimension& d) { return d.dimensionless() ? "dimensionless" : d.str(); }

std::string plural(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

std::string joinPath(const std::vector<std::string>& path) {
  std::string s;
  for (std::size_t i = 0; i < path.size(); ++i) s += (i ? "." : "") + path[i];
  return s;
}

/// Dimension of a product/quotient/power, or nullopt when an exponent leaves int8.
std::optional<Dimension> combine(const Dimension& a, const Dimension& b, int sign_b) {
  int l = a.length + sign_b * b.length;
  int m = a.mass + sign_b * b.mass;
  int t = a.time + sign_b * b.time;
  if (std::abs(l) > 127 || std::abs(m) > 127 || std::abs(t) > 127) return std::nullopt;
  return Dimension{static_cast<std::int8_t>(l), static_cast<std::int8_t>(m),
                   static_cast<std::int8_t>(t)};
}

class Evaluator {
public:
  Evaluator(const Scope& scope, DiagnosticEngine& diags) : scope_(scope), diags_(diags) {}

  Value eval(const ast::Expr& e, int depth) {
    if (depth > kMaxExprDepth) {
      diags_.error(e.range, "expression nested too deeply");
      return Value::makeError(e.range);
    }
    switch (e.kind) {
      case ast::Expr::Kind::Number: return literal(e);
      case ast::Expr::Kind::String: return Value::makeString(e.text(), e.range);
      case ast::Expr::Kind::Bool: return Value::makeBool(e.boolean, e.range);
      case ast::Expr::Kind::Reference: return identifier(e);
      case ast::Expr::Kind::Tuple: {
        std::vector<Value> elements;
        elements.reserve(e.children.size());
        for (const ast::Expr& c : e.children) elements.push_back(eval(c, depth + 1));
        return Value::makeTuple(std::move(elements), e.names(), e.range);
      }
      case ast::Expr::Kind::List: {
        std::vector<Value> elements;
        elements.reserve(e.children.size());
        for (const ast::Expr& c : e.children) elements.push_back(eval(c, depth + 1));
        return Value::makeList(std::move(elements), e.range);
      }
      case ast::Expr::Kind::Unary: {
        if (e.children.size() != 1) return malformed(e);
        Value v = eval(e.children[0], depth + 1);
        if (v.error) return Value::makeError(e.range);
        return unary(e.op, v, e.range);
      }
      case ast::Expr::Kind::Binary: {
        if (e.children.size() != 2) return malformed(e);
        Value a = eval(e.children[0], depth + 1);
        Value b = eval(e.children[1], depth + 1);
        if (a.error || b.error) return Value::makeError(e.range);
        return binary(e.op, a, b, e.range);
      }
      case ast::Expr::Kind::Call: return call(e, depth);
    }
    return malformed(e);
  }

private:
  Value malformed(const ast::Expr& e) {
    diags_.error(e.range, "malformed expression");
    return Value::makeError(e.range);
  }

  Value number(double v, Dimension d, bool bare, SourceRange r) {
    if (!std::isfinite(v)) {
      diags_.error(r, "the result is not a finite number");
      return Value::makeError(r);
    }
    Value out = Value::makeNumber(v, d, r);
    out.bare = bare;
    return out;
  }

  Value literal(const ast::Expr& e) {
    if (e.unit.empty()) return number(e.number, {}, true, e.range);
    const Unit* unit = lookupUnit(e.unit);
    if (unit == nullptr) {
      SourceRange at = e.unitRange();
      Diagnostic& d = diags_.error(at, "unknown unit '" + e.unit + "'");
      if (auto s = nearest(e.unit, unitNames())) d.note("did you mean '" + *s + "'?");
      return Value::makeError(e.range);
    }
    return number(e.number * unit->scale, unit->dimension, false, e.range);
  }

  Value identifier(const ast::Expr& e) {
    if (e.path().size() == 1 && e.path()[0] != "*") {
      const std::string& name = e.path()[0];
      if (const Binding* b = scope_.lookup(name)) {
        if (b->kind == Binding::Kind::Pending) {
          diags_.error(e.range, "'" + name + "' is used before its declaration")
              .note("'" + name + "' is declared here", b->declared_at);
          return Value::makeError(e.range);
        }
        Value v = b->value;
        v.range = e.range;
        return v;
      }
      if (const Unit* unit = lookupUnit(name)) {
        return number(unit->scale, unit->dimension, false, e.range);
      }
    }
    if (e.path().size() > 1 && e.path()[0] != "*") {
      // `joint.Joint_Angle` where `joint` is a parameter (or const) holding a
      // reference: splice the reference in front of the remaining segments.
      const Binding* b = scope_.lookup(e.path()[0]);
      if (b != nullptr && b->kind != Binding::Kind::Pending) {
        const Value& head = b->value;
        if (head.error) return Value::makeError(e.range);
        if (head.kind != Value::Kind::Reference) {
          const char* what = b->kind == Binding::Kind::Parameter ? "template parameter" : "constant";
          diags_.error(e.segmentRanges().empty() ? e.range : e.segmentRanges()[0],
                       "'" + e.path()[0] + "' is a " + what + " holding a " + head.kindName() + " (" +
                           head.str() + "), not a reference to an object: it has no '" + e.path()[1] + "'")
              .note("'" + e.path()[0] + "' is declared here", b->declared_at);
          return Value::makeError(e.range);
        }
        std::vector<std::string> path = head.path();
        std::vector<SourceRange> ranges = head.segmentRanges();
        ranges.resize(path.size(), head.range);
        for (std::size_t i = 1; i < e.path().size(); ++i) {
          path.push_back(e.path()[i]);
          ranges.push_back(i < e.segmentRanges().size() ? e.segmentRanges()[i] : e.range);
        }
        return Value::makeReference(std::move(path), std::move(ranges), e.range);
      }
    }
    return Value::makeReference(e.path(), e.segmentRanges(), e.range);
  }

  /// Reports why `v` cannot take part in arithmetic; false when it is a number.
  bool notNumber(const Value& v, const char* what) {
    if (v.kind == Value::Kind::Number) return false;
    if (v.kind == Value::Kind::Reference && v.path().size() == 1) {
      Diagnostic& d = diags_.error(v.range, "unknown name '" + v.path()[0] + "' in " + what +
                                                ": not a constant, template parameter or unit");
      std::vector<std::string> candidates = scope_.names();
      for (std::string& u : unitNames()) candidates.push_back(std::move(u));
      if (auto s = nearest(v.path()[0], candidates)) d.note("did you mean '" + *s + "'?");
    } else if (v.kind == Value::Kind::Reference) {
      diags_.error(v.range, "'" + joinPath(v.path()) + "' refers to an object; " + what +
                                " needs numbers");
    } else {
      diags_.error(v.range, std::string("a ") + v.kindName() + " cannot be used in " + what);
    }
    return true;
  }

  Value unary(char op, const Value& v, SourceRange r) {
    if (v.kind == Value::Kind::Tuple) {
      std::vector<Value> elements;
      for (const Value& x : v.elements) elements.push_back(unary(op, x, x.range));
      return Value::makeTuple(std::move(elements), v.names(), r);
    }
    if (notNumber(v, "arithmetic")) return Value::makeError(r);
    return number(op == '-' ? -v.number : v.number, v.dimension, v.bare, r);
  }

  Value binary(char op, const Value& a, const Value& b, SourceRange r) {
    switch (op) {
      case '+':
      case '-': return addSub(op, a, b, r);
      case '*': return multiply(a, b, r);
      case '/': return divide(a, b, r);
      case '^': return power(a, b, r);
      default: break;
    }
    diags_.error(r, std::string("unknown operator '") + op + "'");
    return Value::makeError(r);
  }

  Value addSub(char op, const Value& a, const Value& b, SourceRange r) {
    const char* verb = op == '+' ? "add" : "subtract";
    if (a.kind == Value::Kind::Tuple && b.kind == Value::Kind::Tuple) {
      if (a.elements.size() != b.elements.size()) {
        diags_.error(r, std::string("cannot ") + verb + " a " + b.kindName() + (op == '+' ? " to" : " from") +
                            " a " + a.kindName() + ": tuples must have the same length");
        return Value::makeError(r);
      }
      std::vector<Value> elements;
      std::vector<std::string> names = a.names();
      names.resize(a.elements.size());
      for (std::size_t i = 0; i < a.elements.size(); ++i) {
        std::string bn = i < b.names().size() ? b.names()[i] : "";
        if (!names[i].empty() && !bn.empty() && names[i] != bn) {
          diags_.error(r, std::string("cannot ") + verb + " tuples whose elements are named differently ('" +
                              names[i] + "' and '" + bn + "')");
          return Value::makeError(r);
        }
        if (names[i].empty()) names[i] = bn;
        elements.push_back(addSub(op, a.elements[i], b.elements[i], a.elements[i].range.to(b.elements[i].range)));
      }
      return Value::makeTuple(std::move(elements), std::move(names), r);
    }
    if (a.kind == Value::Kind::Tuple || b.kind == Value::Kind::Tuple) {
      if (a.kind == Value::Kind::Number || b.kind == Value::Kind::Number) {
        diags_.error(r, std::string("cannot ") + verb + " a " +
                            (op == '+' ? b.kindName() + " to a " + a.kindName()
                                       : b.kindName() + " from a " + a.kindName()));
        return Value::makeError(r);
      }
    }
    if (notNumber(a, "arithmetic") || notNumber(b, "arithmetic")) return Value::makeError(r);
    if (!a.bare && !b.bare && a.dimension != b.dimension) {
      diags_.error(r, std::string("cannot ") + verb + " " + dimText(b.dimension) +
                          (op == '+' ? " to " : " from ") + dimText(a.dimension) +
                          ": the dimensions differ");
      return Value::makeError(r);
    }
    Dimension d = a.bare ? b.dimension : a.dimension;
    double v = op == '+' ? a.number + b.number : a.number - b.number;
    return number(v, d, a.bare && b.bare, r);
  }

  Value scalarProduct(const Value& a, const Value& b, int sign, SourceRange r) {
    std::optional<Dimension> d = combine(a.dimension, b.dimension, sign);
    if (!d) {
      diags_.error(r, "dimension exponent out of range");
      return Value::makeError(r);
    }
    if (sign < 0 && b.number == 0.0) {
      diags_.error(r, "division by zero");
      return Value::makeError(r);
    }
    double v = sign > 0 ? a.number * b.number : a.number / b.number;
    return number(v, *d, a.bare && b.bare, r);
  }

  Value multiply(const Value& a, const Value& b, SourceRange r) {
    if (a.kind == Value::Kind::Tuple && b.kind == Value::Kind::Tuple) {
      diags_.error(r, "cannot multiply two tuples");
      return Value::makeError(r);
    }
    if (a.kind == Value::Kind::Tuple || b.kind == Value::Kind::Tuple) {
      const Value& t = a.kind == Value::Kind::Tuple ? a : b;
      const Value& s = a.kind == Value::Kind::Tuple ? b : a;
      if (notNumber(s, "arithmetic")) return Value::makeError(r);
      std::vector<Value> elements;
      for (const Value& x : t.elements) {
        elements.push_back(x.kind == Value::Kind::Tuple ? multiply(x, s, x.range) : (notNumber(x, "arithmetic") ? Value::makeError(x.range) : scalarProduct(x, s, 1, x.range)));
      }
      return Value::makeTuple(std::move(elements), t.names(), r);
    }
    if (notNumber(a, "arithmetic") || notNumber(b, "arithmetic")) return Value::makeError(r);
    return scalarProduct(a, b, 1, r);
  }

  Value divide(const Value& a, const Value& b, SourceRange r) {
    if (b.kind == Value::Kind::Tuple) {
      diags_.error(r, "cannot divide by a " + b.kindName());
      return Value::makeError(r);
    }
    if (notNumber(b, "arithmetic")) return Value::makeError(r);
    if (a.kind == Value::Kind::Tuple) {
      std::vector<Value> elements;
      for (const Value& x : a.elements) {
        elements.push_back(x.kind == Value::Kind::Tuple ? divide(x, b, x.range) : (notNumber(x, "arithmetic") ? Value::makeError(x.range) : scalarProduct(x, b, -1, x.range)));
      }
      return Value::makeTuple(std::move(elements), a.names(), r);
    }
    if (notNumber(a, "arithmetic")) return Value::makeError(r);
    return scalarProduct(a, b, -1, r);
  }

  Value power(const Value& a, const Value& b, SourceRange r) {
    if (notNumber(a, "arithmetic") || notNumber(b, "arithmetic")) return Value::makeError(r);
    if (!b.dimension.dimensionless()) {
      diags_.error(b.range, "an exponent must be dimensionless, not " + dimText(b.dimension));
      return Value::makeError(r);
    }
    Dimension d;
    if (!a.dimension.dimensionless()) {
      if (b.number != std::floor(b.number)) {
        diags_.error(b.range, "a quantity in " + dimText(a.dimension) +
                                  " can only be raised to a whole-number power");
        return Value::makeError(r);
      }
      if (std::fabs(b.number) > 127) {
        char power[32];
        std::snprintf(power, sizeof power, "%g", b.number);
        diags_.error(b.range, "the power of a quantity in " + dimText(a.dimension) +
                                  " must lie between -127 and 127, not " + power);
        return Value::makeError(r);
      }
      int n = static_cast<int>(b.number);
      int l = a.dimension.length * n, m = a.dimension.mass * n, t = a.dimension.time * n;
      if (std::abs(l) > 127 || std::abs(m) > 127 || std::abs(t) > 127) {
        diags_.error(r, "dimension exponent out of range");
        return Value::makeError(r);
      }
      d = Dimension{static_cast<std::int8_t>(l), static_cast<std::int8_t>(m),
                    static_cast<std::int8_t>(t)};
    }
    if (a.number == 0.0 && b.number < 0) {
      diags_.error(r, "division by zero (zero raised to a negative power)");
      return Value::makeError(r);
    }
    return number(std::pow(a.number, b.number), d, a.bare && b.bare, r);
  }

  // ---- functions

  bool needDimensionless(const std::string& fn, const Value& v) {
    if (v.dimension.dimensionless()) return true;
    diags_.error(v.range, "'" + fn + "' needs a dimensionless argument (an angle or a ratio), not " +
                              dimText(v.dimension));
    return false;
  }

  /// Common dimension of `args` (bare numbers fit any); false after reporting a mismatch.
  bool sameDimension(const std::string& fn, const std::vector<Value>& args, Dimension* out) {
    const Value* first = nullptr;
    for (const Value& v : args) {
      if (v.bare) continue;
      if (first == nullptr) {
        first = &v;
      } else if (v.dimension != first->dimension) {
        diags_.error(v.range, "the arguments of '" + fn + "' must have the same dimension: " +
                                  dimText(first->dimension) + " and " + dimText(v.dimension))
            .note("the first argument with a dimension is here", first->range);
        return false;
      }
    }
    *out = first ? first->dimension : Dimension{};
    return true;
  }

  Value call(const ast::Expr& e, int depth) {
    const std::string& fn = e.text();
    const Function* f = nullptr;
    for (const Function& c : kFunctions) {
      if (fn == c.name) f = &c;
    }
    if (f == nullptr) {
      Diagnostic& d = diags_.error(e.range, "unknown function '" + fn + "'");
      if (auto s = nearest(fn, functionNames())) {
        d.note("did you mean '" + *s + "'?");
      } else {
        d.note("the functions are " + quotedList(functionNames()));
      }
      return Value::makeError(e.range);
    }
    std::size_t n = e.children.size();
    if (n < f->min_args || (f->max_args != 0 && n > f->max_args)) {
      std::string expected = f->max_args == f->min_args ? plural(f->min_args, "argument")
                             : f->max_args == 0         ? "at least " + plural(f->min_args, "argument")
                                                        : plural(f->max_args, "argument");
      diags_.error(e.range, "function '" + fn + "' takes " + expected + ", but " +
                                std::to_string(n) + (n == 1 ? " was" : " were") + " given");
      return Value::makeError(e.range);
    }
    std::vector<Value> args;
    args.reserve(n);
    bool failed = false;
    for (const ast::Expr& c : e.children) {
      args.push_back(eval(c, depth + 1));
      failed = failed || args.back().error;
    }
    if (failed) return Value::makeError(e.range);
    for (const Value& a : args) {
      if (notNumber(a, ("'" + fn + "'").c_str())) return Value::makeError(e.range);
    }
    SourceRange r = e.range;
    const Value& x = args[0];
    if (fn == "sin" || fn == "cos" || fn == "tan") {
      if (!needDimensionless(fn, x)) return Value::makeError(r);
      double v = fn == "sin" ? std::sin(x.number) : fn == "cos" ? std::cos(x.number) : std::tan(x.number);
      return number(v, {}, x.bare, r);
    }
    if (fn == "asin" || fn == "acos" || fn == "atan") {
      if (!needDimensionless(fn, x)) return Value::makeError(r);
      if (fn != "atan" && (x.number < -1.0 || x.number > 1.0)) {
        diags_.error(x.range, "the argument of '" + fn + "' must lie between -1 and 1, not " + x.str());
        return Value::makeError(r);
      }
      double v = fn == "asin" ? std::asin(x.number) : fn == "acos" ? std::acos(x.number) : std::atan(x.number);
      return number(v, {}, x.bare, r);
    }
    if (fn == "atan2") {
      Dimension d;
      if (!sameDimension(fn, args, &d)) return Value::makeError(r);
      return number(std::atan2(args[0].number, args[1].number), {}, args[0].bare && args[1].bare, r);
    }
    if (fn == "sqrt") {
      const Dimension& d = x.dimension;
      if (d.length % 2 != 0 || d.mass % 2 != 0 || d.time % 2 != 0) {
        diags_.error(x.range, "cannot take the square root of a quantity in " + dimText(d) +
                                  ": its dimension has odd exponents");
        return Value::makeError(r);
      }
      if (x.number < 0) {
        diags_.error(x.range, "cannot take the square root of a negative number (" + x.str() + ")");
        return Value::makeError(r);
      }
      Dimension half{static_cast<std::int8_t>(d.length / 2), static_cast<std::int8_t>(d.mass / 2),
                     static_cast<std::int8_t>(d.time / 2)};
      return number(std::sqrt(x.number), half, x.bare, r);
    }
    if (fn == "abs") return number(std::fabs(x.number), x.dimension, x.bare, r);
    if (fn == "min" || fn == "max") {
      Dimension d;
      if (!sameDimension(fn, args, &d)) return Value::makeError(r);
      const Value* best = &args[0];
      bool bare = true;
      for (const Value& a : args) {
        bare = bare && a.bare;
        if (fn == "min" ? a.number < best->number : a.number > best->number) best = &a;
      }
      return number(best->number, d, bare, r);
    }
    if (fn == "rpy") {
      static const char* kNames[] = {"roll", "pitch", "yaw"};
      std::vector<Value> elements;
      for (std::size_t i = 0; i < 3; ++i) {
        if (!args[i].dimension.dimensionless()) {
          diags_.error(args[i].range, std::string("the ") + kNames[i] + " angle of 'rpy' must be an angle, not " +
                                          dimText(args[i].dimension));
          return Value::makeError(r);
        }
        elements.push_back(args[i]);
      }
      return Value::makeTuple(std::move(elements), {"roll", "pitch", "yaw"}, r);
    }
    diags_.error(r, "function '" + fn + "' is not implemented");
    return Value::makeError(r);
  }

  const Scope& scope_;
  DiagnosticEngine& diags_;
};

}  // namespace

Value evaluate(const ast::Expr& expr, const Scope& scope, DiagnosticEngine& diags) {
  return Evaluator(scope, diags).eval(expr, 0);
}

std::vector<std::string> functionNames() {
  std::vector<std::string> names;
  for (const Function& f : kFunctions) names.emplace_back(f.name);
  return names;
}

}  // namespace chitin
