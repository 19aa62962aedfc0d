// emitExperiment: emitDynamics with each body's declaration as its origin, then the log sampling.
#include "codegen/codegen.h"
#include "diagnostics/source_manager.h"
#include "model/compile_model.h"
#include "passes/pipeline.h"
#include "support/internal_error.h"

namespace chitin::codegen {

GeneratedCode emitExperiment(const model::CompiledExperiment& experiment, CodegenOptions options) {
  const Model& model = experiment.model;
  if (options.body_origin.empty() && options.description && options.sources) {
    options.body_origin.assign(model.nbody, SourceOrigin{});
    for (const auto& [path, body] : experiment.ids.bodies) {
      CHITIN_ASSERT(body >= 0 && body < model.nbody, "codegen: body id out of range in experiment.ids.bodies");
      const Object* object = options.description->names.find(path);
      if (!object || !object->decl) continue;  // bodies the builder made itself have no declaration
      const SourceRange& range = object->decl->range;
      if (!range.valid() || range.file >= options.sources->size()) continue;
      options.body_origin[body] = SourceOrigin{options.sources->file(range.file).path, range.line};
    }
  }
  GeneratedCode code = emitDynamics(model, options);
  code.text += emitLogSampler(experiment.spec.logs);
  return code;
}

}  // namespace chitin::codegen
