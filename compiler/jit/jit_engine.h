// In-process JIT for generated C++ (and user controller sources).
//
//   clang driver -> cc1 arguments -> CompilerInvocation -> EmitLLVMOnlyAction
//   -> llvm::Module -> object file (TargetMachine) -> ORC LLJIT (addObjectFile)
//
// The object file is what the on-disk cache stores (object_cache.h), so a
// second compile of an unchanged source skips clang and code generation.
// This header is free of LLVM and clang headers on purpose (pimpl): the
// rest of chitin links chitin_jit without seeing LLVM.
//
// Threading: a JitEngine is used by one thread at a time. Several engines in
// several threads are fine: each owns its LLVMContext, compiler and LLJIT.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace chitin::jit {

/// One source to compile. `file_name` is what diagnostics call the file
/// ("generated/walk.cpp"); the file need not exist on disk, the text is
/// handed to clang as an in-memory remapped file. `#line` directives in the
/// text are honoured, so errors can point at .chitin or controller files.
struct JitSource {
  std::string file_name;
  std::string text;
};

struct JitOptions {
  int opt_level = 2;                      // -O0 .. -O3
  std::vector<std::string> include_dirs;  // extra -I, searched before the defaults
  std::vector<std::string> defines;       // "NAME" or "NAME=VALUE"
  std::vector<std::string> extra_args;    // passed to the clang driver verbatim
  bool use_cache = true;
  /// Cache directory; empty means $CHITIN_CACHE_DIR, else
  /// $XDG_CACHE_HOME/chitin/jit, else ~/.cache/chitin/jit.
  std::string cache_dir;
};

struct JitDiagnostic {
  enum class Severity { Note, Warning, Error };
  Severity severity = Severity::Error;
  std::string file;  // presumed file name (after #line), may be empty
  unsigned line = 0;
  unsigned column = 0;
  std::string message;
  /// "file:line:col: error: message" as clang prints the first line.
  std::string str() const;
};

/// Compiled code, loaded in its own JITDylib. Keeps the JIT alive that holds
/// its code; destroying it runs the static destructors and frees the code.
class JitModule {
public:
  JitModule(JitModule&&) noexcept;
  JitModule& operator=(JitModule&&) noexcept;
  ~JitModule();

  /// Address of an `extern "C"` symbol defined by this module, or null (the
  /// reason then goes to *error if given).
  void* lookupAddress(const std::string& name, std::string* error = nullptr) const;

  /// `lookup<double(double)>("f")` -> `double (*)(double)`, or null.
  template <typename Fn>
  std::add_pointer_t<std::remove_pointer_t<Fn>> lookup(const std::string& name,
                                                       std::string* error = nullptr) const {
    using Ptr = std::add_pointer_t<std::remove_pointer_t<Fn>>;
    static_assert(std::is_function_v<std::remove_pointer_t<Fn>>, "lookup<FnType>: a function type");
    return reinterpret_cast<Ptr>(lookupAddress(name, error));
  }

  struct Impl;

private:
  friend class JitEngine;
  explicit JitModule(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

struct JitResult {
  std::optional<JitModule> module;        // set on success
  std::vector<JitDiagnostic> diagnostics;  // clang's errors, warnings and notes
  std::string rendered;                    // clang's full text output (with source lines)
  std::vector<std::string> warnings;       // cache problems etc.: reported, not fatal
  std::string error;                       // non-diagnostic failure (driver, codegen, JIT link)
  bool from_cache = false;                 // clang was skipped: the object came from disk
  std::string cache_key;                   // hex key (empty when the cache is off)
  double compile_seconds = 0;              // total wall time of compile()

  bool ok() const { return module.has_value(); }
  /// Errors only, one per line, in str() form.
  std::string errorText() const;
};

struct JitStats {
  std::uint64_t clang_runs = 0;   // frontend invocations
  std::uint64_t cache_hits = 0;
  std::uint64_t cache_misses = 0;
  std::uint64_t cache_rejected = 0;  // corrupt / stale entries deleted
};

class JitEngine {
public:
  JitEngine();
  ~JitEngine();
  JitEngine(const JitEngine&) = delete;
  JitEngine& operator=(const JitEngine&) = delete;

  JitResult compile(const JitSource& src, const JitOptions& options = {});

  const JitStats& stats() const;

  /// Default include directories given to JIT code (runtime headers, Eigen).
  static std::vector<std::string> defaultIncludeDirs();

  struct Impl;

private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace chitin::jit
