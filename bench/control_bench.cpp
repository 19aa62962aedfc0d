// The cost of controllers per simulation step: the hexapod example
// (examples/hexapod) ticked with its 19 controller stubs (TripodGait and 18
// SimplePD with delayed, noisy angle inputs) and without them (same model,
// same integrator, no scheduler). Issue target: the 18 PD controllers add at
// most 0.5 us per step.
#include <benchmark/benchmark.h>

#include <memory>
#include <stdexcept>

#include "model/compile_model.h"
#include "passes/pipeline.h"

namespace {

using namespace chitin;

struct Hexapod {
  SourceManager sources;
  DiagnosticEngine diags{sources, 100};
  std::unique_ptr<CheckedDescription> description;
  std::unique_ptr<model::CompiledExperiment> experiment;
  Hexapod() {
    description = runFrontEnd(std::string(CHITIN_EXAMPLES_DIR) + "/hexapod/hexapod.chitin", FrontEndOptions{},
                              sources, diags);
    if (!description || diags.hasErrors()) throw std::runtime_error("hexapod.chitin does not compile");
    experiment = model::compileModel(*description, diags, {});
    if (!experiment) throw std::runtime_error("hexapod.chitin does not compile");
    experiment->spec.logs.clear();  // time the tick, not the CSV writer
  }
};

Hexapod& hexapod() {
  static Hexapod h;
  return h;
}

void BM_HexapodTick_WithControllers(benchmark::State& state) {
  auto sim = model::makeSimulation(*hexapod().experiment);
  for (auto _ : state) benchmark::DoNotOptimize(sim->tick());
}
BENCHMARK(BM_HexapodTick_WithControllers);

void BM_HexapodTick_NoControllers(benchmark::State& state) {
  const model::CompiledExperiment& x = *hexapod().experiment;
  sim::Simulation sim(x.model, x.spec);
  for (auto _ : state) benchmark::DoNotOptimize(sim.tick());
}
BENCHMARK(BM_HexapodTick_NoControllers);

/// The scheduler alone (channels and 19 controllers), on the hexapod's state.
void BM_HexapodControllersOnly(benchmark::State& state) {
  auto sim = model::makeSimulation(*hexapod().experiment);
  control::Scheduler& s = *hexapod().experiment->schedulers.back();
  for (auto _ : state) s.control(sim->model(), sim->data(), sim->state());
}
BENCHMARK(BM_HexapodControllersOnly);

}  // namespace

BENCHMARK_MAIN();
