// Compile-time evaluation of one expression: arithmetic with dimension
// analysis, units to SI, built-in functions, constants and template parameters.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ast/ast.h"
#include "ast/value.h"
#include "diagnostics/diagnostics.h"

namespace chitin {

/// One name visible to expressions.
struct Binding {
  enum class Kind {
    Const,      // const NAME = value;
    Parameter,  // template parameter, bound at an instantiation
    Pending,    // a const declared later in a visible block: using it is an error
  };
  Kind kind = Kind::Const;
  std::string name;
  Value value;              // Const / Parameter
  SourceRange declared_at;  // the name in its declaration
};

/// The names visible at one point of a file: a chain of block levels, innermost
/// first. Copying a Scope is cheap and takes a snapshot: later definitions in the
/// original are not seen by the copy (levels are shared; each scope sees the
/// first `count` bindings of a level, and one that defines into a level another
/// copy has grown meanwhile gets its own copy of it first).
///
/// A level of more than kIndexFrom bindings keeps a hash index of its names, so
/// define and lookup cost O(block depth), not O(names in the block): a file of
/// 40,000 consts no longer checks in quadratic time.
class Scope {
public:
  static constexpr std::size_t kIndexFrom = 16;

  Scope() = default;

  /// A scope for a block nested in this one: sees everything visible here, and
  /// its own definitions hide outer ones.
  Scope nested() const;

  /// Adds `binding` to the innermost level. If a Const or Parameter of that name
  /// is already defined at the innermost level, nothing is added and that binding
  /// is returned (a redefinition); otherwise returns nullptr.
  const Binding* define(Binding binding);

  /// The Const or Parameter `name` (innermost first); failing that, a Pending
  /// binding of that name; nullptr when the name is not visible at all.
  const Binding* lookup(std::string_view name) const;
  /// Like lookup, but only Const and Parameter bindings outside the innermost level.
  const Binding* lookupOuter(std::string_view name) const;

  /// Names of every visible Const and Parameter (for suggestions).
  std::vector<std::string> names() const;

  /// Number of enclosing block levels (0 for the file's top level).
  unsigned depth() const { return depth_; }
  /// Whether the innermost level looks names up through its hash index (tests).
  bool innermostIndexed() const;

private:
  struct Level;
  struct Frame;
  std::shared_ptr<Level> level_;        // innermost level (null until the first define)
  std::size_t count_ = 0;               // bindings of level_ this scope sees
  std::shared_ptr<const Frame> outer_;  // the enclosing levels, frozen
  unsigned depth_ = 0;
};

/// Evaluates `expr` in `scope`. Errors are reported to `diags`; the result then
/// has `error` set (and so does every tuple or list containing a failed part).
///
/// - Numbers are converted to SI by their unit; a number without a unit is `bare`.
/// - A one-segment identifier is, in order: a Const or Parameter in scope, a unit
///   name (one of that unit, in SI), or else a Reference kept for later passes.
///   Dotted paths stay References; when the first segment is a Const or Parameter
///   holding a Reference, that reference is spliced in (`joint.Joint_Angle` with
///   joint = leftfront.femur gives leftfront.femur.Joint_Angle); one holding any
///   other value is an error.
/// - `+ -` need equal dimensions (a bare number fits any); `* /` combine them;
///   `^` needs a dimensionless exponent, an integer when the base has a dimension.
///   Tuples: `-t`, `t + t` / `t - t` (same arity), `t * x`, `x * t`, `t / x`.
/// - Functions: sin cos tan (dimensionless), asin acos atan, atan2(y, x) (equal
///   dimensions), sqrt (even exponents), abs, min, max (equal dimensions), and
///   rpy(roll, pitch, yaw) -> (roll = .., pitch = .., yaw = ..).
Value evaluate(const ast::Expr& expr, const Scope& scope, DiagnosticEngine& diags);

/// Names of the built-in functions (for suggestions and documentation).
std::vector<std::string> functionNames();

}  // namespace chitin
