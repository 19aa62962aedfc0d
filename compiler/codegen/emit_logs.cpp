// emitLogSampler: the experiment's log sampling as straight-line C++, the
// same rows as sim::Simulation::sampleLogs bit for bit. Each log's interval,
// its columns and the place of every value in its row are constants; values
// stored as plain doubles are copied through the frame's bound pointers,
// computed ones (poses, orientations, flags) come from the runtime
// (chitin_rt_log_read), and rows go to the runtime's writers. A mean log
// (LogMode::Mean) reads every tick and keeps its sums after its row.
#include <sstream>

#include "chitin/sim/simulation.h"
#include "codegen/codegen.h"
#include "codegen/scalar_writer.h"

namespace chitin::codegen {
std::string emitLogSampler(const std::vector<sim::LogSpec>& logs) {
  std::ostringstream o;
  bool reaction = false;
  for (const sim::LogSpec& log : logs)
    for (const sim::LogSignal& s : log.signals)
      reaction = reaction || s.feature.source == sim::FeatureSource::JointReactionForce ||
                 s.feature.source == sim::FeatureSource::JointReactionMoment;
  o << "\n// ==== log sampling: " << logs.size() << " log(s) ====\n";
  o << "// The logs this was generated for (sim::logSamplingSignature); the simulation refuses it for others.\n";
  o << "extern \"C\" unsigned long long chitin_generated_log_signature(void) { return 0x" << std::hex
    << sim::logSamplingSignature(logs) << std::dec << "ull; }\n\n";
  o << "extern \"C\" void chitin_generated_log_sample(ChitinLogFrame* f) {\n";
  o << "  const long k = f->tick;\n";
  o << "  (void)k;\n";
  if (reaction) o << "  bool prepared = false;  // reaction forces are logged: inverse dynamics once per instant\n";
  int signal = 0;
  for (std::size_t l = 0; l < logs.size(); ++l) {
    const sim::LogSpec& log = logs[l];
    int columns = 1;
    for (const sim::LogSignal& s : log.signals) columns += s.feature.width();
    const bool mean = log.mode == sim::LogMode::Mean;
    const std::string due = "k % " + std::to_string(log.interval) + " == 0";
    o << "  // log " << l << ": " << commentText(log.file) << ", every " << log.interval << " tick(s), " << columns
      << " columns" << (mean ? ", the mean of every tick's values" : "") << "\n";
    o << (log.interval == 1 || mean ? std::string("  {\n") : "  if (f->force || " + due + ") {\n");
    if (reaction) o << "    if (!prepared) {\n      chitin_rt_log_prepare(f);\n      prepared = true;\n    }\n";
    o << "    double* row = f->row[" << l << "];\n";
    o << "    row[0] = f->time;\n";
    int column = 1;
    for (const sim::LogSignal& s : log.signals) {
      const int width = s.feature.width();
      if (sim::storedAsPlainDoubles(s.feature.source)) {
        o << "    if (const double* p = f->signal[" << signal << "]) {  // " << commentText(s.path) << "\n";
        for (int c = 0; c < width; ++c) o << "      row[" << column + c << "] = p[" << c << "];\n";
        o << "    } else {\n      chitin_rt_log_read(f, " << signal << ", row + " << column << ");\n    }\n";
      } else {  // computed by the runtime
        o << "    chitin_rt_log_read(f, " << signal << ", row + " << column << ");  // " << commentText(s.path) << "\n";
      }
      column += width;
      ++signal;
    }
    if (mean) {  // as Simulation::sampleLogs: the sums follow the row; none for the t = 0 row
      const std::string n = std::to_string(columns);
      o << "    double* sum = row + " << n << ";\n";
      o << "    if (!f->force) for (int c = 1; c < " << n << "; ++c) sum[c] += row[c];\n";
      o << "    if (f->force || " << due << ") {\n";
      o << "      if (!f->force) for (int c = 1; c < " << n << "; ++c) {\n";
      o << "        row[c] = sum[c] / " << log.interval << ";\n";
      o << "        sum[c] = 0;\n";
      o << "      }\n";
      o << "      chitin_rt_log_write(f, " << l << ");\n";
      o << "    }\n";
    } else {
      o << "    chitin_rt_log_write(f, " << l << ");\n";
    }
    o << "  }\n";
  }
  o << "}\n";
  return o.str();
}

}  // namespace chitin::codegen
