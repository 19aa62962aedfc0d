// The built-in actuator laws: joint torques from commands, set-points and
// state. Pure functions; the registered classes (registry.h) wrap them.
// Torques are N m for revolute and N for prismatic joints.
#pragma once

namespace chitin::sim {

/// Symmetric saturation: clamp(tau, -limit, limit); a limit of +inf passes tau.
double saturate(double tau, double limit);

/// Geared torque motor: tau = sat(gear_ratio * command, torque_limit), where
/// command is the motor-side torque and the limit applies at the joint.
double torqueMotorTorque(double command, double gear_ratio, double torque_limit);

/// Position servo with internal PD: tau = sat(kp (goal - q) - kd qd, torque_limit).
double positionServoTorque(double goal, double q, double qd, double kp, double kd, double torque_limit);

/// Velocity servo: tau = sat(kv (goal_velocity - qd), torque_limit).
double velocityServoTorque(double goal_velocity, double qd, double kv, double torque_limit);

}  // namespace chitin::sim
