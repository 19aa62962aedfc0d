// The built-in sensor laws. Each is a pure function of the state so it can be
// tested alone; the registered classes (registry.h) wrap them.
#pragma once

#include "chitin/data.h"

namespace chitin::sim {

/// Quantisation of an ideal reading to a step of `resolution`:
///   y = resolution * round(x / resolution);   resolution <= 0 passes x through.
double quantise(double value, double resolution);

/// Accelerometer at a body-fixed point p (body frame): the proper acceleration
/// of p in body axes, i.e. what a MEMS accelerometer reads,
///   f = R^T (a_p - g) = a_o + alpha x p + omega x (omega x p) + omega x v_o
/// with (alpha, a_o) = Data::body_acceleration (spatial, already containing -g)
/// and (omega, v_o) = Data::body_velocity. A body at rest reads -g, i.e. +9.81
/// m/s^2 along the world up direction.
Vec3 accelerometerReading(const Data& data, int body, const Vec3& point);

/// Gyro: the body's angular velocity in body axes, omega = Data::body_velocity[0..2].
Vec3 gyroReading(const Data& data, int body);

/// Foot contact switch: on while the contact force magnitude exceeds the
/// threshold,  active = |F| > threshold.
bool contactActive(const Vec3& force, double threshold);

}  // namespace chitin::sim
