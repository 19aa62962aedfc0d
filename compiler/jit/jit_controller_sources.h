// Controller classes compiled from C++ source by the in-process JIT: the
// ControllerSourceCompiler `chitin run` hands to the model compiler.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "jit/jit_engine.h"
#include "model/controller_sources.h"

namespace chitin::jit {

class JitControllerSources : public model::ControllerSourceCompiler {
 public:
  explicit JitControllerSources(JitOptions options = {});
  ~JitControllerSources() override;

  /// Compiles `path` (its CHITIN_REGISTER_CONTROLLER lines run while a
  /// RegistrationScope collects them, its CHITIN_REGISTER_SENSOR / _ACTUATOR
  /// lines while a sim::ClassRegistrationScope does) and adds the controller
  /// classes to `registry`, the sensor and actuator classes to `classes`.
  /// Clang's diagnostics point at the source file; they become the details of
  /// the ControllerSourceError. A source that registers no class is an error.
  std::vector<std::string> load(const std::string& path, control::ControllerRegistry& registry,
                                sim::ClassRegistry& classes) override;

  /// Cache warnings of the compiles so far (corrupt entries, unwritable folder).
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// Wall time of all compiles so far, s.
  double compileSeconds() const { return compile_seconds_; }

 private:
  JitOptions options_;
  JitEngine engine_;
  std::vector<JitModule> modules_;  // the classes' code: must outlive every instance
  std::vector<std::string> warnings_;
  double compile_seconds_ = 0;
};

}  // namespace chitin::jit
