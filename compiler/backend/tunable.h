// Tunable parameters: which parts of the Model the generated dynamics read at
// run time instead of folding them in as constants (docs/backends.md).
//
// A parameter path (`hexapod.lf.femur.mass`, `world.gravity`, a whole LINK
// `hexapod.lf.femur`, wildcards `hexapod.*.femur.mass`) maps onto the code
// generator's flags: a BODY's or LINK's inertial and placement properties ->
// body_tunable; a LINK's damping, friction, armature, limits -> dof_tunable;
// ROBOT and CHAIN placement -> body_tunable of every body under them;
// ENVIRONMENT, GROUND, OBSTACLE, TERRAIN, MATERIAL and the time step ->
// world_tunable. A path that names nothing folded into the dynamics (a
// controller gain, a sensor parameter, a state feature) is accepted as it is:
// it is read by the precompiled runtime and always variable.
#pragma once

#include <string>
#include <vector>

#include "codegen/codegen.h"
#include "diagnostics/diagnostics.h"
#include "model/compile_model.h"
#include "passes/pipeline.h"

namespace chitin::backend {

/// One `--tunable PATH` of the command line.
struct TunablePath {
  std::string path;
  SourceRange range;  // a "<command line>" source entry
};

/// Flags for the experiment's tunable parameters: the EXPERIMENT's `tunable`
/// property (resolved by the front end) plus `extra` (checked here against
/// the feature registry, errors with "did you mean" at their range). Sizes
/// the flag vectors to the Model. False after reporting an error.
bool resolveTunables(const CheckedDescription& description, const model::CompiledExperiment& experiment,
                     const std::vector<TunablePath>& extra, DiagnosticEngine& diags,
                     codegen::CodegenOptions& options);

/// Marks what the parameter `property` of `object` ("" = the whole object)
/// folds into. Returns false when it folds into nothing.
bool markTunable(const Object& object, const std::string& property, const model::CompiledExperiment& experiment,
                 codegen::CodegenOptions& options);

/// `--tunable` arguments to TunablePaths, each registered in `sources` as
/// "<command line>" so messages can quote it.
std::vector<TunablePath> tunablePaths(const std::vector<std::string>& args, SourceManager& sources);

}  // namespace chitin::backend
