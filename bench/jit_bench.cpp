// JIT start-up costs: a cold compile (clang + codegen + link) of a plain
// scalar file and of a light Eigen file, and a cached load (object from disk).
// Numbers are recorded in docs/jit.md.
#include "jit/jit_engine.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

namespace {

using chitin::jit::JitEngine;
using chitin::jit::JitOptions;
using chitin::jit::JitSource;

const JitSource kScalar{"generated/scalar.cpp", R"(
#include <cmath>
extern "C" double step(double* q, double* qd, int n, double dt) {
  double e = 0;
  for (int i = 0; i < n; ++i) {
    double acc = -9.81 * std::sin(q[i]) - 0.1 * qd[i];
    qd[i] += dt * acc;
    q[i] += dt * qd[i];
    e += 0.5 * qd[i] * qd[i] + 9.81 * (1.0 - std::cos(q[i]));
  }
  return e;
}
)"};

const JitSource kEigen{"generated/eigen.cpp", R"(
#include <Eigen/Core>
extern "C" void transform(const double* r, const double* v, double* out) {
  Eigen::Map<const Eigen::Matrix3d> R(r);
  Eigen::Map<const Eigen::Vector3d> V(v);
  Eigen::Map<Eigen::Vector3d> O(out);
  O = R * V + R.transpose() * V;
}
)"};

void compileCold(benchmark::State& state, const JitSource& src) {
  JitEngine engine;
  JitOptions o;
  o.use_cache = false;
  for (auto _ : state) {
    auto r = engine.compile(src, o);
    if (!r.ok()) state.SkipWithError(r.errorText().c_str());
    benchmark::DoNotOptimize(r.module);
  }
}

void BM_JitColdScalar(benchmark::State& state) { compileCold(state, kScalar); }
void BM_JitColdEigen(benchmark::State& state) { compileCold(state, kEigen); }

void BM_JitCachedLoad(benchmark::State& state) {
  std::random_device rd;
  auto dir = std::filesystem::temp_directory_path() / ("chitin-jit-bench-" + std::to_string(rd()));
  JitEngine engine;
  JitOptions o;
  o.cache_dir = dir.string();
  (void)engine.compile(kEigen, o);  // fill the cache
  for (auto _ : state) {
    auto r = engine.compile(kEigen, o);
    if (!r.from_cache) state.SkipWithError("expected a cache hit");
    benchmark::DoNotOptimize(r.module);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace

BENCHMARK(BM_JitColdScalar)->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_JitColdEigen)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_JitCachedLoad)->Unit(benchmark::kMillisecond)->Iterations(50);
BENCHMARK_MAIN();
