// emitExperiment: emitDynamics with each body's declaration as its origin,
// then the log sampling; emitExperimentTick: emitTick with each controller
// stub's declaration as its origin.
#include "chitin/control/tick_program.h"
#include "codegen/codegen.h"
#include "diagnostics/source_manager.h"
#include "model/compile_model.h"
#include "passes/pipeline.h"
#include "support/internal_error.h"

namespace chitin::codegen {
namespace {

// Where the object at `path` was declared, if options can tell.
SourceOrigin originOf(const std::string& path, const CodegenOptions& options) {
  if (!options.description || !options.sources) return {};
  const Object* object = options.description->names.find(path);
  if (!object || !object->decl) return {};  // objects the compiler made itself have no declaration
  const SourceRange& range = object->decl->range;
  if (!range.valid() || range.file >= options.sources->size()) return {};
  return SourceOrigin{options.sources->file(range.file).path, range.line};
}

}  // namespace

GeneratedCode emitExperiment(const model::CompiledExperiment& experiment, CodegenOptions options) {
  const Model& model = experiment.model;
  if (options.body_origin.empty() && options.description && options.sources) {
    options.body_origin.assign(model.nbody, SourceOrigin{});
    for (const auto& [path, body] : experiment.ids.bodies) {
      CHITIN_ASSERT(body >= 0 && body < model.nbody, "codegen: body id out of range in experiment.ids.bodies");
      options.body_origin[body] = originOf(path, options);
    }
  }
  GeneratedCode code = emitDynamics(model, options);
  code.text += emitLogSampler(experiment.spec.logs);
  return code;
}

GeneratedCode emitExperimentTick(const control::TickProgram& program, const std::string& file_name,
                                 const CodegenOptions& options) {
  std::vector<SourceOrigin> origins;
  for (const control::TickStep& step : program.steps) origins.push_back(originOf(step.controller, options));
  return emitTick(program, file_name, origins);
}

}  // namespace chitin::codegen
