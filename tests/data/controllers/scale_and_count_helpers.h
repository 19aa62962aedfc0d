#pragma once

#include "chitin/controller.h"

namespace user {
inline double scaled(double gain, double x) { return gain * x; }
}  // namespace user
