// Helpers for tests that drive a controller directly, without a simulation:
// declare it once and reach its ports (parameters, inputs, outputs) by name.
#pragma once

#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "chitin/controller.h"

namespace chitin::testing_support {

inline constexpr double kPi = 3.14159265358979323846;

/// Declares `c` and gives access to the member variable behind each port.
struct Ports {
  explicit Ports(Controller& c) { c.declare(d); }
  /// Declares `c` with shape parameters applied first (legs = 4, pattern = trot).
  Ports(Controller& c, const std::vector<ShapeValue>& shape) { declareShaped(c, shape, d); }
  double& operator[](const std::string& name) {
    const PortDeclaration* p = d.find(name);
    if (!p) throw std::out_of_range("no port " + name);
    return *p->value;
  }
  /// The "connected" flag of an optional input.
  bool& connected(const std::string& name) {
    const PortDeclaration* p = d.find(name);
    if (!p || !p->connected) throw std::out_of_range("no optional input " + name);
    return *p->connected;
  }
  Declarations d;
};

/// Writes `text` to a file in the test temp folder, unique per process; returns its path.
inline std::string writeTempFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "chitin_stdlib_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace chitin::testing_support
