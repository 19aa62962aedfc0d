// Controller classes given as C++ source in the description:
//
//   CONTROLLER brain { class = "MyPD"; source = "controllers/my_pd.cpp"; ... }
//
// The model compiler does not compile C++ itself (it does not link the JIT);
// whoever runs it hands over a ControllerSourceCompiler through
// CompileOptions::source_compiler. `chitin run` uses the in-process JIT
// (compiler/jit/jit_controller_sources.h); a built executable links the
// sources in and only confirms they are there.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "chitin/control/registry.h"
#include "chitin/sim/registry.h"

namespace chitin::model {

/// A source file that does not compile; `details` holds one compiler
/// diagnostic per entry ("my_pd.cpp:12:5: error: ...").
class ControllerSourceError : public std::runtime_error {
 public:
  ControllerSourceError(const std::string& message, std::vector<std::string> details)
      : std::runtime_error(message), details_(std::move(details)) {}
  const std::vector<std::string>& details() const { return details_; }

 private:
  std::vector<std::string> details_;
};

class ControllerSourceCompiler {
 public:
  virtual ~ControllerSourceCompiler() = default;
  /// Makes the classes that `path` (absolute, normalised) registers with
  /// CHITIN_REGISTER_CONTROLLER available in `registry`, and those it
  /// registers with CHITIN_REGISTER_SENSOR / _ACTUATOR in `classes`; returns
  /// their names. The code must stay loaded as long as this object lives.
  /// Called once per path and registry. Throws ControllerSourceError.
  virtual std::vector<std::string> load(const std::string& path, control::ControllerRegistry& registry,
                                        sim::ClassRegistry& classes) = 0;
};

/// For a built executable: the sources were compiled and linked into it, and
/// their CHITIN_REGISTER_CONTROLLER lines registered the classes in
/// ControllerRegistry::global() before main, so nothing is left to do.
class LinkedControllerSources : public ControllerSourceCompiler {
 public:
  std::vector<std::string> load(const std::string&, control::ControllerRegistry&, sim::ClassRegistry&) override {
    return {};
  }
};

}  // namespace chitin::model
