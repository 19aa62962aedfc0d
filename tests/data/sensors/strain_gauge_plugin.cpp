// A sensor class and an actuator class written outside chitin, as a user
// would: loaded with `--plugin` (built as a shared library) or named as
// `source = "strain_gauge_plugin.cpp";` in a SENSOR or ACTUATOR block.
//
// StrainGauge (on a joint): strain = gain q + rate_gain qd, a gauge on a
//   compliant joint whose reading is linear in its deflection and rate.
// TorsionSpring (on a joint): tau = -stiffness (q - rest), a passive spring.
#include <memory>

#include "chitin/sim/registry.h"

namespace user_classes {

using chitin::sim::ActuatorClass;
using chitin::sim::ActuatorContext;
using chitin::sim::FeatureAccess;
using chitin::sim::FeatureType;
using chitin::sim::ObjectKind;
using chitin::sim::SensorClass;
using chitin::sim::SensorContext;

class StrainGauge final : public chitin::sim::Sensor {
 public:
  void sense(const SensorContext& c) override {
    const double q = c.data.q[c.model.body_q_address[c.object]];
    const double qd = c.data.v[c.model.body_v_address[c.object]];
    c.outputs[0] = c.params[0] * q + c.params[1] * qd;  // params: gain, rate_gain
  }
};

SensorClass strainGaugeClass() {
  SensorClass c;
  c.name = "StrainGauge";
  c.doc = "strain = gain q + rate_gain qd of the joint it is mounted on";
  c.attaches_to = ObjectKind::Joint;
  c.parameters = {{"gain", FeatureType::Scalar, "1/rad", {1e-3}, "strain per rad of deflection"},
                  {"rate_gain", FeatureType::Scalar, "s/rad", {0.0}, "strain per rad/s"}};
  c.outputs = {{"strain", FeatureType::Scalar, "1", FeatureAccess::ReadOnly, "the gauge's reading"}};
  c.create = [](const chitin::Model&, int, const double*) -> std::unique_ptr<chitin::sim::Sensor> {
    return std::make_unique<StrainGauge>();
  };
  return c;
}

class TorsionSpring final : public chitin::sim::Actuator {
 public:
  void actuate(const ActuatorContext& c) override {
    const int dof = c.model.body_v_address[c.object];
    const double tau = -c.params[0] * (c.data.q[c.model.body_q_address[c.object]] - c.params[1]);
    c.generalized_force[dof] += tau;
    c.outputs[0] = tau;  // params: stiffness, rest
  }
};

ActuatorClass torsionSpringClass() {
  ActuatorClass c;
  c.name = "TorsionSpring";
  c.doc = "tau = -stiffness (q - rest) on the joint it drives";
  c.attaches_to = ObjectKind::Joint;
  c.parameters = {{"stiffness", FeatureType::Scalar, "N m/rad", {1.0}, "spring constant", 0.0},
                  {"rest", FeatureType::Scalar, "rad", {0.0}, "angle of zero torque"}};
  c.outputs = {{"torque", FeatureType::Scalar, "N m", FeatureAccess::ReadOnly, "torque of the spring"}};
  c.create = [](const chitin::Model&, int, const double*) -> std::unique_ptr<chitin::sim::Actuator> {
    return std::make_unique<TorsionSpring>();
  };
  return c;
}

}  // namespace user_classes

CHITIN_REGISTER_SENSOR(user_classes::strainGaugeClass)
CHITIN_REGISTER_ACTUATOR(user_classes::torsionSpringClass)
