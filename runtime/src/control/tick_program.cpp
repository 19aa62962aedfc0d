#include "chitin/control/tick_program.h"

#include <cstdio>

#include "chitin/control/random.h"  // fnv1a64

namespace chitin::control {
namespace {

// %a: every bit of the value, so two programs with the same text have the same constants.
std::string exact(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%a", x);
  return buffer;
}

}  // namespace

std::string TickProgram::canonical() const {
  std::string out = "tick-program 1 h=" + exact(timestep) + "\n";
  for (const TickStep& s : steps) {
    // Not the origin: a built executable registers the same class as "static".
    out += "step " + s.controller + " class=" + s.class_name + " type=" + s.cpp_type + " entry=" + s.step_entry +
           " period_ticks=" +
           std::to_string(s.period_ticks) + " period=" + exact(s.period) + " channels=" +
           std::to_string(s.first_input) + "," + std::to_string(s.first_output) + "," + std::to_string(s.end) + "\n";
  }
  for (const TickChannel& c : channels) {
    out += std::string(c.input ? "input " : "output ") + c.label + " m=" + std::to_string(c.sample_ticks) +
           " L=" + std::to_string(c.read_offset) + " R=" + std::to_string(c.ring_size) +
           " lowpass=" + (c.lowpass ? "1" : "0") + " affine=" + (c.affine ? "1" : "0");
    if (c.affine) out += " gain=" + exact(c.gain) + " bias=" + exact(c.bias);
    out += "\n";
  }
  return out;
}

std::uint64_t TickProgram::signature() const { return fnv1a64(canonical()); }

}  // namespace chitin::control
