// ast::Boxed, the owning pointer with value semantics that the AST and its
// values keep their rarely used parts behind, and ast::RareParts, the parts
// that expressions and values share: text, dotted paths, element names.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "diagnostics/source_manager.h"

namespace chitin::ast {

/// A value-semantic owning pointer: copying it copies what it points to. The
/// AST keeps the parts most nodes lack behind one, so that a node without them
/// is small (the AST of a big file is hundreds of thousands of nodes).
template <typename T>
class Boxed {
public:
  Boxed() = default;
  Boxed(const Boxed& other) : p_(other.p_ ? std::make_unique<T>(*other.p_) : nullptr) {}
  Boxed(Boxed&&) noexcept = default;
  Boxed& operator=(const Boxed& other) {
    if (this != &other) p_ = other.p_ ? std::make_unique<T>(*other.p_) : nullptr;
    return *this;
  }
  Boxed& operator=(Boxed&&) noexcept = default;

  /// The boxed value, or null if there is none.
  const T* get() const { return p_.get(); }
  /// The boxed value, made (value-initialised) if there was none.
  T& make() {
    if (!p_) p_ = std::make_unique<T>();
    return *p_;
  }

private:
  std::unique_ptr<T> p_;
};

/// What strings, references and tuples have and numbers do not, out of line:
/// ast::Expr and chitin::Value derive from it, so that the many numbers of a
/// description stay small. The accessors give an empty text or list when
/// there is none.
class RareParts {
public:
  /// String contents (escapes decoded), a Value's Symbol, an Expr's Call function name.
  const std::string& text() const { return parts_.get() ? parts_.get()->text : kNoText; }
  /// Reference segments.
  const std::vector<std::string>& path() const { return parts_.get() ? parts_.get()->path : kNoNames; }
  /// Reference: where each segment is, one per segment.
  const std::vector<SourceRange>& segmentRanges() const {
    return parts_.get() ? parts_.get()->segment_ranges : kNoRanges;
  }
  /// Tuple element names, parallel to the elements ("" = positional), or
  /// empty when every element is positional.
  const std::vector<std::string>& names() const { return parts_.get() ? parts_.get()->names : kNoNames; }

protected:
  struct Parts {
    std::string text;
    std::vector<std::string> path;
    std::vector<SourceRange> segment_ranges;
    std::vector<std::string> names;
  };
  /// The parts, made (empty) if there were none.
  Parts& makeParts() { return parts_.make(); }
  void dropParts() { parts_ = {}; }

private:
  static const std::string kNoText;
  static const std::vector<std::string> kNoNames;
  static const std::vector<SourceRange> kNoRanges;
  Boxed<Parts> parts_;
};

}  // namespace chitin::ast
