// Force and torque pulses on a body: the PERTURB statements of an experiment.
#pragma once

#include <vector>

#include "chitin/data.h"

namespace chitin::sim {

/// A constant world-frame force (acting at a body-fixed point) and torque,
/// switched on over [start, start + duration).
struct PerturbationSpec {
  int body = -1;                  // body id
  Vec3 force = Vec3::Zero();      // world axes, N
  Vec3 torque = Vec3::Zero();     // world axes, N m
  Vec3 point = Vec3::Zero();      // where the force acts, body frame, m (default: the body origin)
  double start = 0;               // s
  double duration = 0;            // s
};

/// Pulse edges closer than this many time steps to a tick boundary are taken
/// to lie on it (start + duration and k h round differently).
constexpr double kPulseEdgeTolerance = 1e-9;

/// Fraction of the tick [t, t + h) that the pulse covers, in [0, 1]. Scaling a
/// tick's wrench by it makes the impulse exactly force * duration under
/// semi-implicit Euler, whether or not the pulse edges fall on tick boundaries
/// (up to kPulseEdgeTolerance h: a coverage within it of 0 or 1 is 0 or 1).
double pulseCoverage(const PerturbationSpec& pulse, double t, double h);

/// Adds every pulse active in the tick [data.time, data.time + h) to
/// data.body_applied_wrench (world axes, [torque; force] about the body origin):
///   w = coverage * [torque + (R point) x force; force]
/// R is the body rotation from data.body_pose_world (current state). Does not
/// clear the wrenches first.
void applyPerturbations(const Model& model, Data& data, const std::vector<PerturbationSpec>& pulses, double h);

}  // namespace chitin::sim
