#include "jit/jit_controller_sources.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace chitin::jit {

JitControllerSources::JitControllerSources(JitOptions options) : options_(std::move(options)) {}

// Instances created from these classes hold vtables in modules_: the owner
// (CompiledExperiment) outlives its simulations, so destroying modules here is safe.
JitControllerSources::~JitControllerSources() = default;

std::vector<std::string> JitControllerSources::load(const std::string& path, control::ControllerRegistry& registry,
                                                    sim::ClassRegistry& classes) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw model::ControllerSourceError("source file '" + path + "' does not exist", {});
  std::ifstream in(path, std::ios::binary);
  if (!in) throw model::ControllerSourceError("cannot read source '" + path + "'", {});
  std::ostringstream text;
  text << in.rdbuf();

  JitOptions options = options_;
  // The source's own folder, so `#include "my_helper.h"` next to it works.
  const std::size_t slash = path.find_last_of('/');
  if (slash != std::string::npos) options.include_dirs.push_back(path.substr(0, slash));

  control::RegistrationScope scope;  // collects the module's registrations while its initialisers run
  sim::ClassRegistrationScope class_scope;
  JitResult result = engine_.compile({path, text.str()}, options);
  compile_seconds_ += result.compile_seconds;
  warnings_.insert(warnings_.end(), result.warnings.begin(), result.warnings.end());
  if (!result.ok()) {
    std::vector<std::string> details;
    for (const JitDiagnostic& d : result.diagnostics)
      if (d.severity == JitDiagnostic::Severity::Error) details.push_back(d.str());
    if (!result.error.empty()) details.push_back(result.error);
    throw model::ControllerSourceError("source '" + path + "' does not compile", std::move(details));
  }
  if (scope.entries().empty() && class_scope.names().empty())
    throw model::ControllerSourceError(
        "source '" + path + "' registers no controller, sensor or actuator class",
        {"add `CHITIN_REGISTER_CONTROLLER(MyClass, \"MyClass\");` (or CHITIN_REGISTER_SENSOR(makeMyClass), "
         "CHITIN_REGISTER_ACTUATOR(makeMyClass)) at namespace scope in the file"});
  std::vector<std::string> names = class_scope.names();
  for (const auto& entry : scope.entries()) names.push_back(entry.name);
  try {
    scope.commit(registry, "jit:" + path);
    class_scope.commit(classes);
  } catch (const std::invalid_argument& e) {
    throw model::ControllerSourceError("source '" + path + "': " + e.what(), {});
  }
  modules_.push_back(std::move(*result.module));
  return names;
}

}  // namespace chitin::jit
