// emitTick: the controllers' tick (control::TickProgram) as straight-line C++.
//
// The same tick as Scheduler::run (runtime/src/control/scheduler.cpp), bit
// for bit, with what that loop looks up at run time fixed in the code:
//   - the execution order, each controller's period and each channel's
//     sample period, delay and ring size are constants, so the ring of a
//     channel is an array of its exact size in one generated state struct;
//   - affine channels are written out as `gain * x + bias` with the constants;
//     the rest (noise, resolution, limits, dropout, lowpass) call the
//     runtime's ChannelStages, the one implementation of those stages;
//   - step() is called directly: through the class's step entry point for
//     the standard library (ControllerClass::step_entry), by its qualified
//     name for a `source =` class compiled into the same code (so it can be
//     inlined), and through the vtable only for classes the code cannot name
//     (plugins, unnamed namespaces).
// The pointer tables of ChitinTickFrame give the bound sources, targets,
// stages and instances; docs/codegen.md ("The control tick").
#include <map>
#include <set>
#include <sstream>

#include "chitin/control/tick_program.h"
#include "codegen/codegen.h"
#include "codegen/scalar_writer.h"
#include "support/internal_error.h"

namespace chitin::codegen {
namespace {

constexpr const char* kJitOrigin = "jit:";

std::string hex64(std::uint64_t x) {
  std::ostringstream out;
  out << "0x" << std::hex << x << "ull";
  return out.str();
}

// How step() of a step is called, and what must be declared or included for it.
enum class CallKind { Entry, Inline, Virtual };

CallKind callKind(const control::TickStep& s) {
  if (s.origin.rfind(kJitOrigin, 0) == 0 && !s.cpp_type.empty()) return CallKind::Inline;
  if (!s.step_entry.empty()) return CallKind::Entry;
  return CallKind::Virtual;
}

// "if (cond) {", or a plain block when the condition is always true.
std::string when(const std::string& condition) { return condition == "true" ? "{" : "if (" + condition + ") {"; }

std::string comment(const std::string& text) {
  std::string out;
  for (char c : text) out += (c == '\n' || c == '\r') ? ' ' : c;
  return out;
}

}  // namespace

std::vector<std::string> tickSources(const control::TickProgram& program) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const control::TickStep& s : program.steps)
    if (callKind(s) == CallKind::Inline) {
      const std::string path = s.origin.substr(std::string(kJitOrigin).size());
      if (seen.insert(path).second) out.push_back(path);
    }
  return out;
}

std::string emitTick(const control::TickProgram& program) {
  std::ostringstream o;
  const int nchannel = static_cast<int>(program.channels.size());
  o << "\n// ==== control tick: " << program.steps.size() << " controller(s), " << nchannel
    << " channel(s), time step " << literal(program.timestep) << " s ====\n";
  for (const std::string& path : tickSources(program))
    o << "#include " << stringLiteral(path) << "  // its step() is called (and inlined) below\n";

  std::set<std::string> entries;
  for (const control::TickStep& s : program.steps)
    if (callKind(s) == CallKind::Entry && entries.insert(s.step_entry).second)
      o << "extern \"C\" void " << s.step_entry << "(void* controller, double t, double period);\n";

  // Channel state: the ring of R samples, its write position, the delivered value.
  o << "\nnamespace {\nstruct ChitinTickState {\n";
  for (int c = 0; c < nchannel; ++c) {
    const control::TickChannel& ch = program.channels[static_cast<std::size_t>(c)];
    o << "  double ring" << c << "[" << ch.ring_size << "];  // " << comment(ch.label) << "\n";
    o << "  double delivered" << c << ";\n";
    if (ch.ring_size > 1) o << "  int pos" << c << ";\n";
  }
  if (nchannel == 0) o << "  double unused;\n";
  o << "};\n}  // namespace\n\n";
  o << "extern \"C\" int chitin_generated_tick_state_size(void) { return (int)sizeof(ChitinTickState); }\n";
  o << "// The program this tick was generated from; the scheduler refuses it for any other.\n";
  o << "extern \"C\" unsigned long long chitin_generated_tick_signature(void) { return "
    << hex64(program.signature()) << "; }\n\n";

  o << "extern \"C\" void chitin_generated_tick(ChitinTickFrame* f) {\n";
  o << "  ChitinTickState& s = *static_cast<ChitinTickState*>(f->state);\n";
  o << "  const long k = f->tick;\n";
  o << "  const double t = f->time;\n";
  o << "  (void)s; (void)k; (void)t;\n";

  auto channel = [&](int c) {
    const control::TickChannel& ch = program.channels[static_cast<std::size_t>(c)];
    const std::string n = std::to_string(c);
    const int m = ch.sample_ticks, L = ch.read_offset, R = ch.ring_size;
    CHITIN_ASSERT(m >= 1 && L >= 0 && R == L / m + 1, "emitTick: inconsistent channel timing");
    o << "  {  // " << (ch.input ? "input " : "output ") << comment(ch.label) << ": sample every " << m
      << " tick(s), delivered " << L << " tick(s) later, ring of " << R << "\n";
    const std::string sample_tick = m == 1 ? "true" : "k % " + std::to_string(m) + " == 0";
    const std::string read = "(f->source[" + n + "] ? *f->source[" + n + "] : chitin_rt_tick_read(f, " + n + "))";
    // A new held value goes into the ring; at tick 0 it fills the ring and is delivered.
    auto push = [&](const std::string& held) {
      o << "      const double held = " << held << ";\n";
      o << "      if (k == 0) {\n";
      o << "        for (int i = 0; i < " << R << "; ++i) s.ring" << n << "[i] = held;\n";
      o << "        s.delivered" << n << " = held;\n";
      o << "      }\n";
      if (R == 1) {
        o << "      s.ring" << n << "[0] = held;\n";
      } else {
        o << "      s.ring" << n << "[s.pos" << n << "] = held;\n";
        o << "      s.pos" << n << " = s.pos" << n << " + 1 == " << R << " ? 0 : s.pos" << n << " + 1;\n";
      }
    };
    if (ch.lowpass) {
      o << "    const double filtered = chitin_rt_channel_advance(f->stages[" << n << "], " << read << ");\n";
      o << "    " << when(sample_tick) << "\n";
      push("filtered");
      o << "    }\n";
    } else {
      o << "    " << when(sample_tick) << "\n";
      o << "      const double x = " << read << ";\n";
      if (ch.affine)
        push(literal(ch.gain) + " * x + " + literal(ch.bias));
      else
        push("chitin_rt_channel_sample(f->stages[" + n + "], x)");
      o << "    }\n";
    }
    std::string delivery_tick;
    if (m == 1)
      delivery_tick = L == 0 ? "true" : "k >= " + std::to_string(L);
    else
      delivery_tick = "k >= " + std::to_string(L) + " && (k - " + std::to_string(L) + ") % " + std::to_string(m) +
                      " == 0";
    o << "    " << (delivery_tick == "true" ? std::string() : "if (" + delivery_tick + ") ") << "s.delivered" << n
      << " = s.ring" << n << "[" << (R == 1 ? std::string("0") : "s.pos" + n) << "];\n";
    o << "    if (f->target[" << n << "]) *f->target[" << n << "] = s.delivered" << n << ";\n";
    o << "    else chitin_rt_tick_write(f, " << n << ", s.delivered" << n << ");\n";
    o << "  }\n";
  };

  for (std::size_t i = 0; i < program.steps.size(); ++i) {
    const control::TickStep& s = program.steps[i];
    const std::string n = std::to_string(i);
    o << "  // ---- " << comment(s.controller) << " (class " << comment(s.class_name) << "), every "
      << s.period_ticks << " tick(s) ----\n";
    for (int c = s.first_input; c < s.first_output; ++c) channel(c);
    o << "  " << when(s.period_ticks == 1 ? "true" : "k % " + std::to_string(s.period_ticks) + " == 0") << "\n";
    switch (callKind(s)) {
      case CallKind::Inline:
        o << "    using Class = ::" << s.cpp_type << ";\n";
        o << "    static_cast<Class*>(static_cast<::chitin::Controller*>(f->controller[" << n
          << "]))->Class::step(t, " << literal(s.period) << ");\n";
        break;
      case CallKind::Entry:
        o << "    " << s.step_entry << "(f->controller[" << n << "], t, " << literal(s.period) << ");\n";
        break;
      case CallKind::Virtual:
        o << "    chitin_rt_controller_step(f->controller[" << n << "], t, " << literal(s.period)
          << ");  // a class this code cannot name\n";
        break;
    }
    o << "    ++*f->invocations[" << n << "];\n";
    o << "  }\n";
    for (int c = s.first_output; c < s.end; ++c) channel(c);
  }
  o << "}\n";
  return o.str();
}

}  // namespace chitin::codegen
