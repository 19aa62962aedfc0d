// Values of evaluated expressions: quantities carry their physical dimension
// and are stored in SI units.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ast/boxed.h"
#include "diagnostics/source_manager.h"

namespace chitin {

/// Exponents of SI base dimensions. Angles are dimensionless (radians).
struct Dimension {
  std::int8_t length = 0;  // m
  std::int8_t mass = 0;    // kg
  std::int8_t time = 0;    // s

  bool dimensionless() const { return length == 0 && mass == 0 && time == 0; }
  bool operator==(const Dimension& o) const {
    return length == o.length && mass == o.mass && time == o.time;
  }
  bool operator!=(const Dimension& o) const { return !(*this == o); }
  Dimension operator*(const Dimension& o) const;
  Dimension operator/(const Dimension& o) const;
  Dimension pow(int exponent) const;
  /// "m/s^2", "kg", "N/m" where a named unit fits, "1" for dimensionless.
  std::string str() const;

  static Dimension none() { return {}; }
  static Dimension length1() { return {1, 0, 0}; }
  static Dimension mass1() { return {0, 1, 0}; }
  static Dimension time1() { return {0, 0, 1}; }
};

struct Value : ast::RareParts {
  enum class Kind : std::uint8_t {
    Number,     // `number` in SI, `dimension`
    String,     // text()
    Bool,       // `boolean`
    Symbol,     // text(): a bare identifier kept as a name: enumerations (uniform), materials
    Reference,  // a dotted path to an object or feature, resolved later: path(), segmentRanges()
    Tuple,      // `elements`, names() ("" = positional; none at all if all are)
    List,       // `elements`
  };

  double number = 0.0;
  std::vector<Value> elements;  // Tuple, List
  SourceRange range;  // the expression this value came from
  Kind kind = Kind::Number;
  Dimension dimension;
  bool boolean = false;
  /// Number written without a unit anywhere in its derivation (`0.001`, `2 * 3`):
  /// it fits any dimension and is taken as SI. `30 deg`, `2 cm / 1 cm` are not bare.
  bool bare = false;
  /// Evaluation failed and the error has been reported: later passes say nothing
  /// more about this value (set on tuples/lists containing such a value too).
  bool error = false;

  // Text (String, Symbol), reference path and segment ranges, and tuple
  // names are RareParts: text(), path(), segmentRanges(), names(). The
  // mutable accessors make the out-of-line part.
  std::string& mutableText() { return makeParts().text; }
  std::vector<std::string>& mutablePath() { return makeParts().path; }
  std::vector<SourceRange>& mutableSegmentRanges() { return makeParts().segment_ranges; }
  std::vector<std::string>& mutableNames() { return makeParts().names; }

  static Value makeNumber(double v, Dimension d = {}, SourceRange r = {});
  static Value makeString(std::string s, SourceRange r = {});
  static Value makeBool(bool b, SourceRange r = {});
  static Value makeSymbol(std::string s, SourceRange r = {});
  static Value makeReference(std::vector<std::string> path, std::vector<SourceRange> segments,
                             SourceRange r = {});
  static Value makeTuple(std::vector<Value> elements, std::vector<std::string> names,
                         SourceRange r = {});
  static Value makeList(std::vector<Value> elements, SourceRange r = {});
  /// A placeholder for a failed evaluation (`error` set).
  static Value makeError(SourceRange r = {});

  /// Readable rendering: "0.04 m", "(1, 0, 0)", "\"SimplePD\"", "robot1.leg1".
  std::string str() const;
  /// Name of the kind for messages: "number", "string", "3-tuple", ...
  std::string kindName() const;
};

}  // namespace chitin
