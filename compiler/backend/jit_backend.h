// The JIT backend: the experiment's generated dynamics compiled in process
// (compiler/jit/, on-disk object cache) and installed as
// Model::compiled_dynamics. docs/backends.md.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "backend/run_experiment.h"
#include "codegen/codegen.h"
#include "jit/jit_engine.h"

namespace chitin::backend {

struct JitInstall {
  std::shared_ptr<jit::JitModule> module;       // the dynamics: alive as long as the Model's compiled_dynamics is used
  std::shared_ptr<jit::JitModule> tick_module;  // the controllers' tick (null without controllers)
  double seconds = 0;                      // emit + compile (or cache load)
  bool from_cache = false;
  bool tick = false;                       // the controllers' tick is generated too
  std::vector<std::string> warnings;       // cache problems
};

/// Emits the experiment's dynamics and its controllers' tick
/// (model::tickProgram), compiles them as two modules on two threads (default
/// cache) and installs
/// chitin_generated_dynamics into `experiment.model` and the tick into
/// `experiment.generated_tick` (with the classes of `source =` files the tick
/// inlined in place of the separately compiled ones in controller_classes).
/// Returns 0, 1 if the controllers cannot be built, or 2 after printing an internal compiler error to `err` (the
/// generated code does not compile or lacks its symbols: a chitin bug).
/// Cache warnings are printed to `err` as warnings.
int installJitDynamics(model::CompiledExperiment& experiment, const codegen::CodegenOptions& options,
                       JitInstall& out, std::ostream& err);

/// Options of every JIT compile of controller code (and generated code).
jit::JitOptions controllerJitOptions();

/// Compiles `source = "x.cpp";` controllers with the JIT; the engine is made
/// at the first such source, so runs without one do not pay for it.
std::shared_ptr<model::ControllerSourceCompiler> makeJitControllerSources();

/// `chitin run --backend=jit`.
class JitBackend : public DynamicsBackend {
 public:
  int prepare(model::CompiledExperiment& experiment, const CheckedDescription& description, SourceManager& sources,
              DiagnosticEngine& diags, const RunOptions& options) override;
  std::string summary() const override;
  const JitInstall& install() const { return install_; }

 private:
  JitInstall install_;
};

}  // namespace chitin::backend
