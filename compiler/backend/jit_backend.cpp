#include "backend/jit_backend.h"

#include <chrono>
#include <iostream>

#include "chitin/control/tick_program.h"
#include "jit/jit_controller_sources.h"
#include "jit/jit_engine.h"
#include "support/internal_error.h"

namespace chitin::backend {
namespace {

class LazyJitControllerSources : public model::ControllerSourceCompiler {
 public:
  std::vector<std::string> load(const std::string& path, control::ControllerRegistry& registry) override {
    if (!impl_) impl_ = std::make_unique<jit::JitControllerSources>(controllerJitOptions());
    std::vector<std::string> names = impl_->load(path, registry);
    for (; reported_ < impl_->warnings().size(); ++reported_)
      std::cerr << "chitin: warning: " << impl_->warnings()[reported_] << "\n";
    return names;
  }

 private:
  std::unique_ptr<jit::JitControllerSources> impl_;
  std::size_t reported_ = 0;
};

// `registry` with the classes of `scope` (registered by the generated
// module's copy of the `source =` files) in place of the same names.
std::shared_ptr<control::ControllerRegistry> withClassesOf(const control::RegistrationScope& scope,
                                                           const control::ControllerRegistry& registry) {
  auto out = std::make_shared<control::ControllerRegistry>();
  for (const std::string& name : registry.names()) {
    bool replaced = false;
    for (const auto& e : scope.entries()) replaced = replaced || e.name == name;
    if (!replaced) out->add(*registry.find(name));
  }
  scope.commit(*out, "jit:generated");
  return out;
}

}  // namespace

jit::JitOptions controllerJitOptions() {
  jit::JitOptions o;
  // No FMA contraction: the generated dynamics reproduce the runtime (built
  // without it) bit for bit, and controller code compiled on its own or into
  // the generated module must give the same values as each other.
  o.extra_args.push_back("-ffp-contract=off");
  return o;
}

std::shared_ptr<model::ControllerSourceCompiler> makeJitControllerSources() {
  return std::make_shared<LazyJitControllerSources>();
}

int installJitDynamics(model::CompiledExperiment& x, const codegen::CodegenOptions& options, JitInstall& out,
                       std::ostream& err) {
  const auto start = std::chrono::steady_clock::now();
  codegen::CodegenOptions o = options;
  if (o.file_name.empty() || o.file_name == "generated.cpp")
    o.file_name = "generated/" + (x.experiment.empty() ? std::string("experiment") : x.experiment) + ".cpp";
  std::optional<control::TickProgram> program;
  if (o.tick == nullptr) {
    try {
      program = model::tickProgram(x);
    } catch (const sim::SimulationError& e) {
      err << "chitin: error: " << e.what() << "\n";
      return 1;
    }
    if (program) o.tick = &*program;
  }
  const codegen::GeneratedCode code = codegen::emitExperiment(x, o);

  jit::JitEngine engine;
  const jit::JitOptions jit_options = controllerJitOptions();
  // `source =` files the tick includes register their classes again while the
  // module initialises: collected here, they replace the separately compiled
  // ones, so every instance runs the code its tick inlined.
  control::RegistrationScope scope;
  jit::JitResult r = engine.compile({code.file_name, code.text}, jit_options);
  for (const std::string& w : r.warnings) err << "chitin: warning: " << w << "\n";
  auto internal = [&](const std::string& what) {
    err << "chitin: internal compiler error: " << what << "\n";
    if (!r.rendered.empty()) err << r.rendered;
    if (!r.error.empty()) err << r.error << "\n";
    err << "chitin: this is a bug in chitin, not in your file; please report it "
           "(`chitin emit` prints the generated code; `--backend=interp` runs without it)\n";
    return 2;
  };
  if (!r.ok()) return internal("the generated code for '" + code.file_name + "' does not compile");

  std::string lookup_error;
  auto dynamics = r.module->lookup<void(const void*, void*, const double*, const double*, int)>(
      "chitin_generated_dynamics", &lookup_error);
  auto check = r.module->lookup<const char*(const void*)>("chitin_generated_check", &lookup_error);
  if (dynamics == nullptr || check == nullptr)
    return internal("the generated code for '" + code.file_name + "' lacks its entry points: " + lookup_error);
  if (const char* differs = check(&x.model))
    return internal("the generated code does not match the model it was generated from: " + std::string(differs));
  control::GeneratedTick tick;
  if (o.tick) {
    tick.tick = r.module->lookup<void(ChitinTickFrame*)>("chitin_generated_tick", &lookup_error);
    auto signature = r.module->lookup<unsigned long long()>("chitin_generated_tick_signature", &lookup_error);
    auto state_size = r.module->lookup<int()>("chitin_generated_tick_state_size", &lookup_error);
    if (tick.tick == nullptr || signature == nullptr || state_size == nullptr)
      return internal("the generated code for '" + code.file_name + "' lacks its tick entry points: " + lookup_error);
    tick.signature = signature();
    tick.state_size = state_size();
    if (!codegen::tickSources(*o.tick).empty()) {
      try {
        x.controller_classes = withClassesOf(
            scope, x.controller_classes ? *x.controller_classes : control::ControllerRegistry::global());
      } catch (const std::invalid_argument& e) {
        return internal(std::string("the generated module's controller classes: ") + e.what());
      }
    }
  }

  out.module = std::make_shared<jit::JitModule>(std::move(*r.module));
  x.generated_code = out.module;
  out.from_cache = r.from_cache;
  out.tick = o.tick != nullptr;
  out.warnings = r.warnings;
  x.model.compiled_dynamics = dynamics;
  x.generated_tick = tick;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return 0;
}

int JitBackend::prepare(model::CompiledExperiment& x, const CheckedDescription& description, SourceManager& sources,
                        DiagnosticEngine&, const RunOptions&) {
  // Everything is folded: this process compiles the code for exactly this Model and these controllers.
  codegen::CodegenOptions options;
  options.description = &description;  // #line and comments name the declarations
  options.sources = &sources;
  return installJitDynamics(x, options, install_, std::cerr);
}

std::string JitBackend::summary() const {
  return "jit, " + std::string(install_.from_cache ? "loaded from the cache" : "compiled") + " in " +
         formatSeconds(install_.seconds) + (install_.from_cache ? " (cached)" : " (cold)") +
         (install_.tick ? ", controllers in generated code" : "");
}

}  // namespace chitin::backend
