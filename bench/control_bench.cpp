// The cost of controllers per simulation step, on the hexapod example
// (examples/hexapod: rk4, h = 0.25 ms, 19 controller stubs = TripodGait and 18
// SimplePD at 1 ms, 90 channels; each PD reads its angle through a 4 ms
// delayed, gaussian-noisy channel sampled every 1 ms and its velocity through
// a 4 ms delayed channel). Issue target: the 18 PD controllers add at most
// 0.5 us per simulation step.
//
//   BM_Scheduler                 Scheduler::control alone, on the hexapod's state
//   BM_SchedulerGenerated        the same with the generated tick (JIT backend,
//                                compiler/codegen/emit_tick.cpp) installed
//   BM_Tick_WithControllers      a full tick, the 19 controllers walking the robot
//   BM_Tick_NoControllers        a full tick of the same model without them
//
// The two full-tick benchmarks replay the same stretch: every kBlock ticks
// (25 ms) the simulation goes back to its initial pose (Data and SimState
// copied back, the scheduler reset; not timed), so both tick the same robot
// standing on its six feet, walking or not, with the same contacts. Without
// controllers the torques stay 0 and the robot only sags by a millimetre or
// so within a block. Every iteration is one simulation step; the summary
// printed at the end gives the per-step costs and their difference.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>

#include <sstream>

#include "backend/jit_backend.h"
#include "model/compile_model.h"
#include "passes/pipeline.h"

namespace {

using namespace chitin;

constexpr int kBlock = 100;  // ticks replayed from the initial pose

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

/// The same experiment with its dynamics and controllers' tick JIT-compiled.
struct HexapodJit : Hexapod {
  backend::JitInstall install;
  HexapodJit() {
    std::ostringstream err;
    if (backend::installJitDynamics(*experiment, codegen::CodegenOptions{}, install, err) != 0)
      throw std::runtime_error("the JIT backend failed: " + err.str());
  }
};

HexapodJit& hexapodJit() {
  static HexapodJit h;
  return h;
}

/// Ticks `sim`, going back to its initial state every kBlock ticks (untimed).
void replay(benchmark::State& state, sim::Simulation& sim, control::Scheduler* scheduler) {
  const Data initial_data = sim.data();
  const sim::SimState initial_state = sim.state();
  int left = kBlock;
  for (auto _ : state) {
    if (left-- == 0) {
      state.PauseTiming();
      sim.data() = initial_data;  // same sizes: no reallocation, the scheduler's bindings stay
      sim.state() = initial_state;
      if (scheduler) scheduler->reset();
      sim.refresh();
      left = kBlock - 1;
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(sim.tick());
  }
}

void BM_Scheduler(benchmark::State& state) {
  auto sim = model::makeSimulation(*hexapod().experiment);
  control::Scheduler& s = *hexapod().experiment->schedulers.back();
  for (auto _ : state) s.control(sim->model(), sim->data(), sim->state());
  state.counters["channels"] = 90;
  state.counters["controllers"] = s.controllerCount();
}
BENCHMARK(BM_Scheduler);

void BM_SchedulerGenerated(benchmark::State& state) {
  auto sim = model::makeSimulation(*hexapodJit().experiment);
  control::Scheduler& s = *hexapodJit().experiment->schedulers.back();
  if (!s.usesGeneratedTick()) {
    state.SkipWithError(("the generated tick was refused: " + hexapodJit().experiment->generated_tick_refused).c_str());
    return;
  }
  for (auto _ : state) s.control(sim->model(), sim->data(), sim->state());
  state.counters["controllers"] = s.controllerCount();
}
BENCHMARK(BM_SchedulerGenerated);

void BM_Tick_WithControllers(benchmark::State& state) {
  auto sim = model::makeSimulation(*hexapod().experiment);
  replay(state, *sim, hexapod().experiment->schedulers.back().get());
}
BENCHMARK(BM_Tick_WithControllers);

void BM_Tick_NoControllers(benchmark::State& state) {
  const model::CompiledExperiment& x = *hexapod().experiment;
  sim::Simulation sim(x.model, x.spec);
  replay(state, sim, nullptr);
}
BENCHMARK(BM_Tick_NoControllers);

/// The console output, plus the CPU time per step of each benchmark for the summary.
class Reporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> ns_per_step;
  void ReportRuns(const std::vector<Run>& runs) override {
    // One repetition: its time; several: their median.
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      if (run.run_type != Run::RT_Iteration && !median) continue;
      const std::string name = run.run_name.function_name;
      if (!median && medians_.count(name)) continue;
      if (median) medians_.insert(name);
      ns_per_step[name] = run.GetAdjustedCPUTime() * 1e9 / benchmark::GetTimeUnitMultiplier(run.time_unit);
    }
    ConsoleReporter::ReportRuns(runs);
  }

 private:
  std::set<std::string> medians_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  Reporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  auto us = [&](const char* name) {
    auto it = reporter.ns_per_step.find(name);
    return it == reporter.ns_per_step.end() ? -1.0 : it->second * 1e-3;
  };
  const double scheduler = us("BM_Scheduler"), generated = us("BM_SchedulerGenerated"),
               with = us("BM_Tick_WithControllers"), without = us("BM_Tick_NoControllers");
  std::printf("\nhexapod, per simulation step (CPU time; rk4, h = 0.25 ms; 19 controllers, 90 channels):\n");
  if (scheduler >= 0)
    std::printf("  controllers, scheduler alone      %8.3f us   (target: <= 0.5 us)  %s\n", scheduler,
                scheduler <= 0.5 ? "met" : "NOT MET");
  if (generated >= 0)
    std::printf("  controllers, generated tick       %8.3f us   (%.2fx faster than the scheduler's general tick)\n",
                generated, generated > 0 && scheduler > 0 ? scheduler / generated : 0.0);
  if (with >= 0 && without >= 0)
    std::printf("  full tick with / without them     %8.3f / %.3f us, difference %.3f us\n"
                "  (the difference of two full ticks is noisier than the scheduler alone; it also\n"
                "   contains the dynamics' response to the torques)\n",
                with, without, with - without);
  return 0;
}
