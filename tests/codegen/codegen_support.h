// Helpers for the code generator tests: JIT the emitted dynamics of a Model,
// random states, and a field-by-field comparison of two Data.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>

#include "chitin/data.h"
#include "codegen/codegen.h"
#include "jit/jit_engine.h"

namespace chitin::codegen::test {

using CheckFn = const char* (*)(const void*);

/// JIT-compiled generated code for one Model.
struct Jitted {
  std::unique_ptr<jit::JitModule> module;
  CompiledDynamicsFn dynamics = nullptr;
  CheckFn check = nullptr;
  std::string text;  // the emitted source
};

/// Emits and compiles; fails the current test (and returns dynamics null) on error.
/// The object cache is shared by the whole test run ($CHITIN_CODEGEN_TEST_CACHE or a temp folder).
Jitted jitGenerated(const GeneratedCode& code);
Jitted jitModel(const Model& model, const CodegenOptions& options = {});

/// A random state around qpos0: joints +-0.6 rad, free bases moved by up to
/// `base_offset` (z lowered by up to `sink`) with a random tilt of up to
/// `tilt` rad and a unit quaternion; velocities of size `speed`.
struct StateSpread {
  double base_offset = 0.02;
  double sink = 0.0;
  double tilt = 0.3;
  double joint = 0.6;
  double speed = 1.0;
  bool expect_touch = false;  // some state must have a sphere in contact
};
void randomState(const Model& model, std::mt19937& rng, const StateSpread& spread, VecX& q, VecX& v);
/// Random applied_force on every dof, and wrenches on every other body (the rest stay zero).
void randomInputs(const Model& model, std::mt19937& rng, Data& data);

/// Every output of forwardDynamics agrees within rel_tol times the largest
/// magnitude of that field (exact where the field is all zero).
void expectSameOutputs(const Model& model, const Data& general, const Data& generated, double rel_tol,
                       const std::string& context);

/// Runs general and generated forwardDynamics on `states` random states of
/// `model` (inputs random too, anchors committed) and compares everything.
/// rel_tol 0: every double must be exactly equal (the generated code is meant
/// to reproduce the runtime bit for bit).
void compareOnRandomStates(const Model& model, CompiledDynamicsFn dynamics, int states, unsigned seed,
                           const StateSpread& spread, const std::string& context, double rel_tol = 1e-10);

}  // namespace chitin::codegen::test
