// The scheduler's tick as plain data: what a code generator needs to emit the
// same tick with direct calls and compile-time channel sizes
// (compiler/codegen/emit_tick.cpp), and what Scheduler::useGeneratedTick
// compares against such code (TickProgram::signature).
//
// Steps are the controllers in execution order; each owns the channels
// [first_input, first_output) (inputs, advanced before step()) and
// [first_output, end) (outputs, advanced after it). See scheduler.h for the
// tick's order and scheduler.cpp (Scheduler::Hot) for the channel schedule:
// samples at ticks 0, m, 2m, ...; deliveries at L, L + m, L + 2m, ... of the
// oldest of R = L / m + 1 stored samples.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace chitin::control {

struct TickChannel {
  std::string label;    // "robot1.brain.angle"
  bool input = true;    // an INPUTVAR (else an OUTPUTVAR)
  int sample_ticks = 1; // m
  int read_offset = 0;  // L: delay in ticks (one less on a stale source, see BasicChannel::compensateStaleSource)
  int ring_size = 1;    // R = L / m + 1
  bool lowpass = false; // ChannelStages::advance every tick
  bool affine = false;  // held = gain * x + bias (no noise, resolution, limits, dropout or lowpass)
  double gain = 1, bias = 0;  // meaningful when affine
};

struct TickStep {
  std::string controller;  // instance name ("robot1.brain")
  std::string class_name;  // registered class
  std::string origin;      // ControllerClass::origin ("stdlib", "jit:/abs/src.cpp", ...)
  std::string step_entry;  // ControllerClass::step_entry ("" = none)
  std::string cpp_type;    // ControllerClass::cpp_type ("" = unknown)
  int period_ticks = 1;
  double period = 0;       // period_ticks * timestep, s
  int first_input = 0, first_output = 0, end = 0;  // channel ranges
};

struct TickProgram {
  double timestep = 0;
  std::vector<TickStep> steps;
  std::vector<TickChannel> channels;

  /// One line per step and channel with every value the tick depends on
  /// (names, classes and how they are called, periods, channel timing and
  /// affine constants, exactly). The origin is left out: a built executable
  /// registers a class compiled into it as "static".
  std::string canonical() const;
  /// FNV-1a of canonical(): generated code returns it, the scheduler compares.
  std::uint64_t signature() const;
};

}  // namespace chitin::control
