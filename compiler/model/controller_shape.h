// Internal to the model compiler: the shape parameters of a CONTROLLER stub
// (chitin::ShapeDeclarations: `legs = 4; pattern = trot; phases = (...)`),
// read for the feature registry (ports) and the controllers phase.
#pragma once

#include <string>
#include <vector>

#include "chitin/controller.h"
#include "passes/bind_names.h"

namespace chitin::model {

struct Context;

/// The values `stub` writes for the shape parameters in `shape`, in the
/// stub's order. A value of the wrong kind (a count that is not a bare whole
/// number, a choice that is not a name, a list that is not bare numbers in
/// cycles) is left out; with `c` it is reported at the property, and so is a
/// `--set` of a shape parameter (the ports are decided from the file).
std::vector<ShapeValue> stubShape(const Object& stub, const std::vector<ShapeDeclaration>& shape, Context* c);

/// Whether `name` is one of the shape parameters in `shape`.
bool isShapeParameter(const std::vector<ShapeDeclaration>& shape, const std::string& name);

}  // namespace chitin::model
