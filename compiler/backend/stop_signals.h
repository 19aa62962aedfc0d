// SIGINT and SIGTERM during a run (`chitin run` and built executables).
//
// The first signal asks the run to stop after the current tick: flag()
// becomes true, Simulation::run ends, the logs are flushed and closed, the
// summary printed, and the exit status is 128 + the signal (130 for SIGINT,
// 143 for SIGTERM), so a script can tell an interrupted run from a complete
// one. When the run has not ended a second later, a note says how to stop at
// once. A second signal ends the process at once, even when a controller is
// stuck inside its step(): a watchdog thread writes each log's complete rows
// (the writers lock their buffers, so a row being sampled is never written
// half) and exits with 128 + that signal. SIGXFSZ is ignored while alive, so
// a file-size limit makes log writes fail with a message instead of killing
// the process.
#pragma once

#include <atomic>
#include <thread>

namespace chitin::sim {
class Simulation;
}

namespace chitin::backend {

class StopSignals {
 public:
  StopSignals();  // one at a time
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// True once SIGINT or SIGTERM arrived.
  const std::atomic<bool>& flag() const;
  /// 128 + the first signal, or 0 when none arrived.
  int exitStatus() const;
  /// The simulation whose logs a second signal flushes (null: none). The
  /// caller clears it before destroying the simulation (WatchedSimulation).
  void watch(sim::Simulation* simulation);

 private:
  void watchdog();
  std::thread thread_;
  void (*previous_int_)(int) = nullptr;
  void (*previous_term_)(int) = nullptr;
  void (*previous_xfsz_)(int) = nullptr;
};

/// Watches a simulation for as long as it lives in a scope; declare it after
/// the simulation so it stops watching before the simulation is destroyed.
class WatchedSimulation {
 public:
  WatchedSimulation(StopSignals& signals, sim::Simulation* simulation) : signals_(signals) {
    signals_.watch(simulation);
  }
  ~WatchedSimulation() { signals_.watch(nullptr); }
  WatchedSimulation(const WatchedSimulation&) = delete;
  WatchedSimulation& operator=(const WatchedSimulation&) = delete;

 private:
  StopSignals& signals_;
};

}  // namespace chitin::backend
