// ast::Boxed: the owning pointer with value semantics that the AST and its
// values keep their rarely used parts behind.
#pragma once

#include <memory>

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

}  // namespace chitin::ast
