#include "jit/jit_engine.h"

#include "jit/object_cache.h"

#include <clang/Basic/Diagnostic.h>
#include <clang/Basic/DiagnosticOptions.h>
#include <clang/Basic/FileManager.h>
#include <clang/Basic/SourceManager.h>
#include <clang/Basic/Version.h>
#include <clang/CodeGen/CodeGenAction.h>
#include <clang/Driver/Compilation.h>
#include <clang/Driver/Driver.h>
#include <clang/Driver/Job.h>
#include <clang/Driver/Tool.h>
#include <clang/Frontend/CompilerInstance.h>
#include <clang/Frontend/CompilerInvocation.h>
#include <clang/Frontend/TextDiagnosticPrinter.h>
#include <clang/Lex/PreprocessorOptions.h>

#include <llvm/Config/llvm-config.h>
#include <llvm/ExecutionEngine/Orc/CompileUtils.h>
#include <llvm/ExecutionEngine/Orc/ExecutionUtils.h>
#include <llvm/ExecutionEngine/Orc/JITTargetMachineBuilder.h>
#include <llvm/ExecutionEngine/Orc/LLJIT.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>
#include <llvm/Support/Host.h>
#include <llvm/Support/MemoryBuffer.h>
#include <llvm/Support/TargetSelect.h>
#include <llvm/Support/raw_ostream.h>
#include <llvm/Target/TargetMachine.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#ifndef CHITIN_JIT_CLANG_PATH
#define CHITIN_JIT_CLANG_PATH "/usr/lib/llvm-14/bin/clang++"
#endif
#ifndef CHITIN_JIT_RUNTIME_INCLUDE_DIR
#define CHITIN_JIT_RUNTIME_INCLUDE_DIR ""
#endif
#ifndef CHITIN_JIT_EIGEN_INCLUDE_DIR
#define CHITIN_JIT_EIGEN_INCLUDE_DIR "/usr/include/eigen3"
#endif
#ifndef CHITIN_JIT_CHITIN_VERSION
#define CHITIN_JIT_CHITIN_VERSION "unknown"
#endif

namespace chitin::jit {

namespace {

// Names of the functions that replace llvm.global_ctors / llvm.global_dtors.
// Objects added with addObjectFile get no initializer support from LLJIT's
// generic platform (it lowers constructors only for IR modules), so the engine
// lowers them itself before code generation and calls these explicitly.
constexpr const char* kInitFn = "__chitin_jit_init";
constexpr const char* kFiniFn = "__chitin_jit_fini";

// Bump when the object layout or the lowering above changes.
constexpr const char* kCacheFormat = "chitin-jit-format-1";

std::string llvmErrorText(llvm::Error err) {
  std::string s;
  llvm::raw_string_ostream os(s);
  os << err;
  return os.str();
}

void initialiseLLVMOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    llvm::InitializeNativeTarget();
    llvm::InitializeNativeTargetAsmPrinter();
    llvm::InitializeNativeTargetAsmParser();
  });
}

// Records each diagnostic (with its presumed location, so #line applies) and
// lets clang's own printer render the full text.
class CollectingConsumer : public clang::DiagnosticConsumer {
public:
  CollectingConsumer(std::vector<JitDiagnostic>& out, llvm::raw_ostream& text,
                     clang::DiagnosticOptions* opts)
      : out_(out), printer_(text, opts) {}

  void BeginSourceFile(const clang::LangOptions& lo, const clang::Preprocessor* pp) override {
    printer_.BeginSourceFile(lo, pp);
  }
  void EndSourceFile() override { printer_.EndSourceFile(); }

  void HandleDiagnostic(clang::DiagnosticsEngine::Level level,
                        const clang::Diagnostic& info) override {
    clang::DiagnosticConsumer::HandleDiagnostic(level, info);
    printer_.HandleDiagnostic(level, info);
    JitDiagnostic d;
    switch (level) {
      case clang::DiagnosticsEngine::Ignored: return;
      case clang::DiagnosticsEngine::Note:
      case clang::DiagnosticsEngine::Remark: d.severity = JitDiagnostic::Severity::Note; break;
      case clang::DiagnosticsEngine::Warning: d.severity = JitDiagnostic::Severity::Warning; break;
      case clang::DiagnosticsEngine::Error:
      case clang::DiagnosticsEngine::Fatal: d.severity = JitDiagnostic::Severity::Error; break;
    }
    llvm::SmallString<256> msg;
    info.FormatDiagnostic(msg);
    d.message = msg.str().str();
    if (info.getLocation().isValid() && info.hasSourceManager()) {
      clang::PresumedLoc p = info.getSourceManager().getPresumedLoc(info.getLocation());
      if (p.isValid()) {
        d.file = p.getFilename();
        d.line = p.getLine();
        d.column = p.getColumn();
      }
    }
    out_.push_back(std::move(d));
  }

private:
  std::vector<JitDiagnostic>& out_;
  clang::TextDiagnosticPrinter printer_;
};

// Moves the entries of `array_name` (llvm.global_ctors/dtors) into one external
// function `fn_name` that calls them in priority order (reversed for dtors).
void lowerStructors(llvm::Module& m, const char* array_name, const char* fn_name, bool reverse) {
  std::vector<std::pair<std::uint64_t, llvm::Function*>> fns;
  if (llvm::GlobalVariable* gv = m.getNamedGlobal(array_name)) {
    if (gv->hasInitializer()) {
      if (auto* arr = llvm::dyn_cast<llvm::ConstantArray>(gv->getInitializer())) {
        for (llvm::Use& op : arr->operands()) {
          auto* cs = llvm::dyn_cast<llvm::ConstantStruct>(op.get());
          if (!cs || cs->getNumOperands() < 2) continue;
          auto* prio = llvm::dyn_cast<llvm::ConstantInt>(cs->getOperand(0));
          auto* fn = llvm::dyn_cast<llvm::Function>(cs->getOperand(1)->stripPointerCasts());
          if (fn) fns.emplace_back(prio ? prio->getZExtValue() : 65535, fn);
        }
      }
    }
    gv->eraseFromParent();
  }
  std::stable_sort(fns.begin(), fns.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  if (reverse) std::reverse(fns.begin(), fns.end());
  llvm::LLVMContext& ctx = m.getContext();
  auto* fty = llvm::FunctionType::get(llvm::Type::getVoidTy(ctx), false);
  auto* f = llvm::Function::Create(fty, llvm::GlobalValue::ExternalLinkage, fn_name, m);
  llvm::IRBuilder<> b(llvm::BasicBlock::Create(ctx, "entry", f));
  for (auto& p : fns) b.CreateCall(p.second->getFunctionType(), p.second);
  b.CreateRetVoid();
}

// __cxa_atexit for JIT code. Clang registers the destructors of static
// objects with __cxa_atexit(fn, obj, &__dso_handle); the process's own
// version would run them at exit, after the module's code is freed. LLJIT's
// generic platform (LLVM 14) interposes only atexit, so each JITDylib gets
// this one, and a module runs its entries (keyed by its __dso_handle) when it
// is destroyed. Entries of a module that is never destroyed are never run.
std::mutex g_atexit_mutex;
std::map<void*, std::vector<std::pair<void (*)(void*), void*>>> g_atexit;

extern "C" int chitinJitCxaAtExit(void (*fn)(void*), void* arg, void* dso) {
  std::lock_guard<std::mutex> lock(g_atexit_mutex);
  g_atexit[dso].emplace_back(fn, arg);
  return 0;
}

void runAtExit(void* dso) {
  std::vector<std::pair<void (*)(void*), void*>> entries;
  {
    std::lock_guard<std::mutex> lock(g_atexit_mutex);
    auto it = g_atexit.find(dso);
    if (it == g_atexit.end()) return;
    entries = std::move(it->second);
    g_atexit.erase(it);
  }
  for (auto e = entries.rbegin(); e != entries.rend(); ++e) e->first(e->second);
}

}  // namespace

// ---------------------------------------------------------------------------

std::string JitDiagnostic::str() const {
  std::string s;
  if (!file.empty()) {
    s += file;
    if (line) s += ":" + std::to_string(line) + ":" + std::to_string(column);
    s += ": ";
  }
  s += severity == Severity::Error ? "error: " : severity == Severity::Warning ? "warning: " : "note: ";
  s += message;
  return s;
}

std::string JitResult::errorText() const {
  std::string s;
  for (const JitDiagnostic& d : diagnostics)
    if (d.severity == JitDiagnostic::Severity::Error) s += d.str() + "\n";
  if (!error.empty()) s += error + "\n";
  return s;
}

// ---------------------------------------------------------------------------

// The LLJIT is shared by the engine and every module it produced, so a module
// may outlive its engine.
struct JitState {
  std::unique_ptr<llvm::orc::LLJIT> jit;
  unsigned next_dylib = 0;
  // ORC reports the cause of a failed materialisation (e.g. "Symbols not
  // found: [ foo ]") through the session's error reporter, not through the
  // lookup's error: collect it here so compile() can return it.
  std::mutex mutex;
  std::vector<std::string> session_errors;

  std::string takeSessionErrors() {
    std::lock_guard<std::mutex> lock(mutex);
    std::string s;
    for (const std::string& e : session_errors) s += (s.empty() ? "" : "; ") + e;
    session_errors.clear();
    return s;
  }
};

struct JitModule::Impl {
  std::shared_ptr<JitState> state;
  llvm::orc::JITDylib* dylib = nullptr;
  bool initialised = false;

  ~Impl() {
    if (!state || !dylib) return;
    auto& jit = *state->jit;
    if (initialised) {
      if (auto dso = jit.lookup(*dylib, "__dso_handle"))
        runAtExit(reinterpret_cast<void*>(static_cast<std::uintptr_t>(dso->getAddress())));
      else
        llvm::consumeError(dso.takeError());
    }
    if (!initialised) {
      // never ran its constructors: run no destructors either
    } else if (auto fini = jit.lookup(*dylib, kFiniFn)) {
      reinterpret_cast<void (*)()>(static_cast<std::uintptr_t>(fini->getAddress()))();
    } else {
      llvm::consumeError(fini.takeError());
    }
    llvm::consumeError(jit.deinitialize(*dylib));  // runs __cxa_atexit destructors of this module
    llvm::consumeError(jit.getExecutionSession().removeJITDylib(*dylib));
  }
};

JitModule::JitModule(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
JitModule::JitModule(JitModule&&) noexcept = default;
JitModule& JitModule::operator=(JitModule&&) noexcept = default;
JitModule::~JitModule() = default;

void* JitModule::lookupAddress(const std::string& name, std::string* error) const {
  if (!impl_) {
    if (error) *error = "empty JitModule";
    return nullptr;
  }
  auto sym = impl_->state->jit->lookup(*impl_->dylib, name);
  if (!sym) {
    std::string msg = llvmErrorText(sym.takeError());
    if (error) *error = msg;
    return nullptr;
  }
  return reinterpret_cast<void*>(static_cast<std::uintptr_t>(sym->getAddress()));
}

// ---------------------------------------------------------------------------

struct JitEngine::Impl {
  llvm::LLVMContext context;
  std::shared_ptr<JitState> state;
  JitStats stats;
  std::string init_error;

  Impl() {
    initialiseLLVMOnce();
    auto jtmb = llvm::orc::JITTargetMachineBuilder::detectHost();
    if (!jtmb) {
      init_error = "JIT: cannot detect the host target: " + llvmErrorText(jtmb.takeError());
      return;
    }
    jtmb->setRelocationModel(llvm::Reloc::PIC_);
    jtmb->setCodeModel(llvm::CodeModel::Small);
    auto jit = llvm::orc::LLJITBuilder().setJITTargetMachineBuilder(std::move(*jtmb)).create();
    if (!jit) {
      init_error = "JIT: cannot create LLJIT: " + llvmErrorText(jit.takeError());
      return;
    }
    state = std::make_shared<JitState>();
    state->jit = std::move(*jit);
    std::weak_ptr<JitState> weak = state;
    state->jit->getExecutionSession().setErrorReporter([weak](llvm::Error err) {
      std::string text = llvmErrorText(std::move(err));
      if (auto s = weak.lock()) {
        std::lock_guard<std::mutex> lock(s->mutex);
        s->session_errors.push_back(std::move(text));
      }
    });
  }

  std::vector<std::string> driverArgs(const JitSource& src, const JitOptions& o) const {
    std::vector<std::string> a = {CHITIN_JIT_CLANG_PATH, "-fsyntax-only", "-std=c++17",
                                  "-O" + std::to_string(std::clamp(o.opt_level, 0, 3)), "-fPIC",
                                  "-fno-color-diagnostics"};
    for (const std::string& d : o.include_dirs) a.push_back("-I" + d);
    for (const std::string& d : defaultIncludeDirs()) a.push_back("-isystem" + d);
    for (const std::string& d : o.defines) a.push_back("-D" + d);
    for (const std::string& e : o.extra_args) a.push_back(e);
    a.push_back("-xc++");
    a.push_back(src.file_name);
    return a;
  }

  std::string cacheKey(const JitSource& src, const std::vector<std::string>& args) const {
    CacheKeyBuilder k;
    k.add(kCacheFormat).add(CHITIN_JIT_CHITIN_VERSION).add(LLVM_VERSION_STRING)
        .add(clang::getClangFullVersion()).add(llvm::sys::getProcessTriple())
        .add(llvm::sys::getHostCPUName().str());
    k.add(std::to_string(args.size()));
    for (const std::string& a : args) k.add(a);
    k.add(src.file_name).add(src.text);
    return k.hex();
  }

  // Loads an object file into a fresh JITDylib and runs its initialisers.
  std::optional<JitModule> load(const std::string& object, const std::string& name,
                                std::string& error) {
    auto& jit = *state->jit;
    auto jd = jit.createJITDylib("chitin.jit." + std::to_string(state->next_dylib++));
    if (!jd) {
      error = "JIT: " + llvmErrorText(jd.takeError());
      return std::nullopt;
    }
    auto impl = std::make_unique<JitModule::Impl>();
    impl->state = state;
    impl->dylib = &*jd;
    auto gen = llvm::orc::DynamicLibrarySearchGenerator::GetForCurrentProcess(
        jit.getDataLayout().getGlobalPrefix());
    if (!gen) {
      error = "JIT: " + llvmErrorText(gen.takeError());
      return std::nullopt;
    }
    jd->addGenerator(std::move(*gen));
    // The generic platform's helpers (__lljit.platform_support_instance,
    // __lljit_run_atexits) live in the main JITDylib.
    jd->addToLinkOrder(jit.getMainJITDylib());
    llvm::orc::SymbolMap interposes;
    interposes[jit.mangleAndIntern("__cxa_atexit")] = llvm::JITEvaluatedSymbol(
        llvm::pointerToJITTargetAddress(&chitinJitCxaAtExit),
        llvm::JITSymbolFlags::Exported | llvm::JITSymbolFlags::Callable);
    if (auto err = jd->define(llvm::orc::absoluteSymbols(std::move(interposes)))) {
      error = "JIT: " + llvmErrorText(std::move(err));
      return std::nullopt;
    }
    if (auto err = jit.addObjectFile(*jd, llvm::MemoryBuffer::getMemBufferCopy(object, name))) {
      error = "JIT: cannot add object: " + llvmErrorText(std::move(err));
      return std::nullopt;
    }
    if (auto err = jit.initialize(*jd)) {
      error = "JIT: initialisation failed: " + llvmErrorText(std::move(err));
      return std::nullopt;
    }
    // Looking up the init function materialises the object: unresolved
    // symbols are reported here rather than at the first user lookup.
    auto init = jit.lookup(*jd, kInitFn);
    if (!init) {
      error = "JIT: cannot link " + name + ": " + llvmErrorText(init.takeError());
      std::string cause = state->takeSessionErrors();
      if (!cause.empty()) error += " (" + cause + ")";
      return std::nullopt;
    }
    impl->initialised = true;
    reinterpret_cast<void (*)()>(static_cast<std::uintptr_t>(init->getAddress()))();
    return JitModule(std::move(impl));
  }

  // clang -> llvm::Module -> object file. Returns false on error (diagnostics
  // or result.error set).
  bool compileToObject(const JitSource& src, const JitOptions& o,
                       const std::vector<std::string>& args, JitResult& result,
                       std::string& object, std::vector<CacheDependency>& deps) {
    std::string rendered;
    llvm::raw_string_ostream rendered_os(rendered);

    // 1. Driver: turns a clang++ command line into cc1 arguments (finds the
    // resource dir and libstdc++).
    llvm::IntrusiveRefCntPtr<clang::DiagnosticOptions> driver_opts = new clang::DiagnosticOptions;
    CollectingConsumer driver_consumer(result.diagnostics, rendered_os, driver_opts.get());
    clang::DiagnosticsEngine driver_diags(new clang::DiagnosticIDs, driver_opts, &driver_consumer,
                                          /*ShouldOwnClient=*/false);
    clang::driver::Driver driver(CHITIN_JIT_CLANG_PATH, llvm::sys::getProcessTriple(), driver_diags,
                                 "chitin jit");
    driver.setCheckInputsExist(false);
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    std::unique_ptr<clang::driver::Compilation> comp(driver.BuildCompilation(argv));
    const llvm::opt::ArgStringList* cc1 = nullptr;
    if (comp && !driver_diags.hasErrorOccurred()) {
      for (const clang::driver::Command& job : comp->getJobs())
        if (llvm::StringRef(job.getCreator().getName()) == "clang") {
          cc1 = &job.getArguments();
          break;
        }
    }
    if (!cc1) {
      rendered_os.flush();
      result.rendered = rendered;
      if (result.diagnostics.empty()) result.error = "JIT: the clang driver produced no compile job";
      return false;
    }

    // 2. Invocation, with the source as an in-memory file.
    auto invocation = std::make_shared<clang::CompilerInvocation>();
    if (!clang::CompilerInvocation::CreateFromArgs(*invocation, *cc1, driver_diags)) {
      rendered_os.flush();
      result.rendered = rendered;
      if (result.diagnostics.empty()) result.error = "JIT: invalid compiler arguments";
      return false;
    }
    invocation->getPreprocessorOpts().addRemappedFile(
        src.file_name, llvm::MemoryBuffer::getMemBufferCopy(src.text, src.file_name).release());
    invocation->getFrontendOpts().DisableFree = false;  // long-lived host: free the AST
    invocation->getCodeGenOpts().DisableFree = false;
    invocation->getDiagnosticOpts().ShowColors = false;

    // 3. Frontend + IR generation (clang also runs the -O pipeline here).
    clang::CompilerInstance ci;
    ci.setInvocation(invocation);
    // Fresh diagnostics: reusing the driver's engine floods errors from
    // libstdc++ headers (toolchain notes).
    CollectingConsumer consumer(result.diagnostics, rendered_os, &ci.getDiagnosticOpts());
    ci.createDiagnostics(&consumer, /*ShouldOwnClient=*/false);
    ci.setVerboseOutputStream(rendered_os);  // "1 error generated." goes to the result, not stderr
    clang::EmitLLVMOnlyAction action(&context);
    ++stats.clang_runs;
    bool ok = ci.ExecuteAction(action);
    rendered_os.flush();
    result.rendered = rendered;
    std::unique_ptr<llvm::Module> module = ok ? action.takeModule() : nullptr;
    if (!ok || !module || ci.getDiagnostics().hasErrorOccurred()) {
      if (result.diagnostics.empty()) result.error = "JIT: compilation failed";
      return false;
    }

    // Files clang read (for the cache's staleness check).
    if (ci.hasSourceManager()) {
      std::set<std::string> seen;
      clang::SourceManager& sm = ci.getSourceManager();
      for (auto it = sm.fileinfo_begin(); it != sm.fileinfo_end(); ++it) {
        std::string p = it->first->getName().str();
        if (p == src.file_name) continue;
        std::error_code ec;
        std::string abs = std::filesystem::absolute(p, ec).lexically_normal().string();
        if (ec || !seen.insert(abs).second) continue;
        if (auto d = statDependency(abs)) deps.push_back(*d);
      }
    }

    // 4. Code generation to an object file.
    lowerStructors(*module, "llvm.global_ctors", kInitFn, /*reverse=*/false);
    lowerStructors(*module, "llvm.global_dtors", kFiniFn, /*reverse=*/true);
    auto jtmb = llvm::orc::JITTargetMachineBuilder::detectHost();
    if (!jtmb) {
      result.error = "JIT: " + llvmErrorText(jtmb.takeError());
      return false;
    }
    jtmb->setRelocationModel(llvm::Reloc::PIC_);
    jtmb->setCodeModel(llvm::CodeModel::Small);
    static const llvm::CodeGenOpt::Level levels[] = {llvm::CodeGenOpt::None, llvm::CodeGenOpt::Less,
                                                     llvm::CodeGenOpt::Default,
                                                     llvm::CodeGenOpt::Aggressive};
    jtmb->setCodeGenOptLevel(levels[std::clamp(o.opt_level, 0, 3)]);
    auto tm = jtmb->createTargetMachine();
    if (!tm) {
      result.error = "JIT: " + llvmErrorText(tm.takeError());
      return false;
    }
    llvm::orc::SimpleCompiler codegen(**tm);
    auto obj = codegen(*module);
    if (!obj) {
      result.error = "JIT: code generation failed: " + llvmErrorText(obj.takeError());
      return false;
    }
    object = (*obj)->getBuffer().str();
    return true;
  }
};

JitEngine::JitEngine() : impl_(std::make_unique<Impl>()) {}
JitEngine::~JitEngine() = default;

const JitStats& JitEngine::stats() const { return impl_->stats; }

std::vector<std::string> JitEngine::defaultIncludeDirs() {
  std::vector<std::string> dirs;
  if (*CHITIN_JIT_RUNTIME_INCLUDE_DIR) dirs.push_back(CHITIN_JIT_RUNTIME_INCLUDE_DIR);
  if (*CHITIN_JIT_EIGEN_INCLUDE_DIR) dirs.push_back(CHITIN_JIT_EIGEN_INCLUDE_DIR);
  return dirs;
}

JitResult JitEngine::compile(const JitSource& src, const JitOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  JitResult result;
  auto finish = [&]() -> JitResult {
    result.compile_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return std::move(result);
  };
  if (!impl_->state) {
    result.error = impl_->init_error;
    return finish();
  }
  const std::string name = src.file_name.empty() ? std::string("jit-input.cpp") : src.file_name;
  JitSource source{name, src.text};
  const std::vector<std::string> args = impl_->driverArgs(source, options);

  std::optional<ObjectCache> cache;
  if (options.use_cache) {
    cache.emplace(options.cache_dir);
    result.cache_key = impl_->cacheKey(source, args);
    bool rejected = false;
    if (auto object = cache->load(result.cache_key, result.warnings, &rejected)) {
      std::string error;
      if (auto m = impl_->load(*object, name, error)) {
        ++impl_->stats.cache_hits;
        result.from_cache = true;
        result.module = std::move(m);
        return finish();
      }
      // A valid-looking entry that does not link (e.g. the host lost a symbol):
      // never trust it, rebuild.
      result.warnings.push_back("JIT cache entry " + cache->entryPath(result.cache_key) +
                                " does not load (" + error + "); deleted, recompiling");
      std::error_code ec;
      std::filesystem::remove(cache->entryPath(result.cache_key), ec);
      rejected = true;
    }
    if (rejected) ++impl_->stats.cache_rejected;
    ++impl_->stats.cache_misses;
  }

  std::string object;
  std::vector<CacheDependency> deps;
  if (!impl_->compileToObject(source, options, args, result, object, deps)) return finish();
  std::string error;
  auto m = impl_->load(object, name, error);
  if (!m) {
    result.error = error;
    return finish();
  }
  if (cache) cache->store(result.cache_key, object, deps, result.warnings);
  result.module = std::move(m);
  return finish();
}

}  // namespace chitin::jit
