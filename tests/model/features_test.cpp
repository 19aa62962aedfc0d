// The computed features (Robot_*, Body_External*, Body_AngularAcceleration,
// Contact_Position / Contact_Depth, Experiment_Time) against closed forms
// (Controller_Steps, Perturb_Active: steps_and_pulse_features_test.cpp),
// components of vector features (`Contact_Force.z`, `.norm`) in logs and
// controller inputs, LOG `mode = mean`, reading another controller's port,
// and a CONTACT's own material combined with the ground's.
#include <gtest/gtest.h>

#include <cmath>

#include "model_test_support.h"
#include "schema/schema.h"

namespace chitin::model::test {
namespace {

constexpr double kG = 9.81;

std::vector<double> readPath(const Compiled& c, sim::Simulation& s, const std::string& path) {
  const FeatureEntry* e = c.experiment->features.find(path);
  EXPECT_TRUE(e && e->ref) << path << "\n" << c.messages();
  if (!e || !e->ref) return {NAN, NAN, NAN, NAN};
  std::vector<double> v(4, NAN);
  s.read(*e->ref, v.data());
  return v;
}

std::unique_ptr<Compiled> compileIn(const std::string& text, const std::string& dir) {
  CompileOptions o;
  o.output_dir = freshDir(dir);
  o.force = true;
  return compileText(text, o);
}

// ---- robot features ----

const char* kFalling = R"(
ROBOT ball { BODY b { mass = 2 kg; sphere = 5 cm; position = (0.5, 0, 10 m); } }
ROBOT post { base = fixed; BODY p { mass = 7 kg; sphere = 5 cm; position = (1, 0, 3 m); } }
EXPERIMENT e { duration = 0.5 s; timestep = 1 ms; integrator = rk4; }
)";

TEST(RobotFeatures, FreeFallMomentumEnergyAndCentreOfMass) {
  auto c = compileIn(kFalling, "free_fall");
  ASSERT_TRUE(c->experiment) << c->messages();
  auto s = makeSimulation(*c->experiment);
  EXPECT_NEAR(readPath(*c, *s, "ball.Robot_Energy")[0], 2 * kG * 10, 1e-12);
  EXPECT_EQ(readPath(*c, *s, "ball.Robot_KineticEnergy")[0], 0);
  s->run();
  const double t = 0.5;
  EXPECT_NEAR(readPath(*c, *s, "e.Experiment_Time")[0], t, 1e-15);
  const std::vector<double> p = readPath(*c, *s, "ball.Robot_Momentum");
  EXPECT_NEAR(p[0], 0, 1e-12);
  EXPECT_NEAR(p[2], -2 * kG * t, 1e-10);  // m g t
  const std::vector<double> com = readPath(*c, *s, "ball.Robot_CenterOfMass");
  EXPECT_NEAR(com[0], 0.5, 1e-12);
  EXPECT_NEAR(com[2], 10 - 0.5 * kG * t * t, 1e-10);
  EXPECT_NEAR(readPath(*c, *s, "ball.Robot_KineticEnergy")[0], 0.5 * 2 * std::pow(kG * t, 2), 1e-9);
  EXPECT_NEAR(readPath(*c, *s, "ball.Robot_PotentialEnergy")[0], 2 * kG * com[2], 1e-9);
  EXPECT_NEAR(readPath(*c, *s, "ball.Robot_Energy")[0], 2 * kG * 10, 1e-9);
  // Per robot: the fixed post neither moves nor counts in the ball's sums.
  EXPECT_EQ(readPath(*c, *s, "post.Robot_Momentum")[2], 0);
  EXPECT_NEAR(readPath(*c, *s, "post.Robot_PotentialEnergy")[0], 7 * kG * 3, 1e-12);
  EXPECT_NEAR(readPath(*c, *s, "post.Robot_CenterOfMass")[0], 1, 1e-15);
}

TEST(RobotFeatures, PendulumEnergyIsTheClosedFormAndConserved) {
  CompileOptions o;
  o.output_dir = freshDir("pendulum_energy");
  auto c = compileFile(std::string(CHITIN_EXAMPLES_DIR) + "/pendulum/pendulum.chitin", o);
  ASSERT_TRUE(c->experiment) << c->messages();
  auto s = makeSimulation(*c->experiment);
  // Pivot 0.1 kg at z = 1 m; the rod's point mass 0.5 kg at L = 0.5 m, 5 deg from hanging.
  const double e0 = kG * (0.1 * 1 + 0.5 * (1 - 0.5 * std::cos(5 * M_PI / 180)));
  EXPECT_NEAR(readPath(*c, *s, "pendulum.Robot_Energy")[0], e0, 1e-12);
  EXPECT_NEAR(readPath(*c, *s, "pendulum.Robot_KineticEnergy")[0], 0, 1e-15);
  double drift = 0, largest_kinetic = 0;
  for (int k = 0; k < 2000; ++k) {
    s->tick();
    drift = std::max(drift, std::abs(readPath(*c, *s, "pendulum.Robot_Energy")[0] - e0));
    largest_kinetic = std::max(largest_kinetic, readPath(*c, *s, "pendulum.Robot_KineticEnergy")[0]);
  }
  EXPECT_LT(drift, 1e-9 * e0);
  // At the bottom all of the drop m g L (1 - cos 5 deg) is kinetic.
  EXPECT_NEAR(largest_kinetic, 0.5 * kG * 0.5 * (1 - std::cos(5 * M_PI / 180)), 1e-6);
}

TEST(RobotFeatures, CentreOfMassOfTwoBodies) {
  auto c = compileIn(R"(
ENVIRONMENT w { gravity = (0, 0, 0); }
ROBOT r { base = fixed; BODY pedestal { mass = 1 kg; sphere = 1 cm; position = (0, 0, 1 m); }
  CHAIN arm { LINK l { dh = (alpha = 0, a = 0, d = 0, theta = 0); mass = 3 kg; length = 40 cm; initial = 90 deg; } } }
EXPERIMENT e { duration = 0.01 s; timestep = 1 ms; }
)",
                     "com");
  ASSERT_TRUE(c->experiment) << c->messages();
  auto s = makeSimulation(*c->experiment);
  // The link's centre of mass (length/2 along its x axis) is at (0, 0.2, 1): (1 (0,0,1) + 3 (0,0.2,1)) / 4.
  const std::vector<double> com = readPath(*c, *s, "r.Robot_CenterOfMass");
  EXPECT_NEAR(com[0], 0, 1e-15);
  EXPECT_NEAR(com[1], 0.15, 1e-15);
  EXPECT_NEAR(com[2], 1, 1e-15);
}

TEST(RobotFeatures, SpinningBodyAngularMomentumIsIOmega) {
  // A free box in zero gravity, spun up about z by a torque pulse: L = tau T = I w.
  auto c = compileIn(R"(
ENVIRONMENT w { gravity = (0, 0, 0); }
ROBOT r { BODY b { mass = 2 kg; box = (20 cm, 10 cm, 5 cm); position = (1, 2, 3); } }
EXPERIMENT e { duration = 0.2 s; timestep = 1 ms;
  PERTURB spin { at = 0; duration = 0.1 s; body = r.b; torque = (0, 0, 0.05 N*m); } }
)",
                     "spin");
  ASSERT_TRUE(c->experiment) << c->messages();
  auto s = makeSimulation(*c->experiment);
  s->run(0.05);
  // Inside the pulse the external wrench is the torque alone; the torque's rate is the angular acceleration.
  const double izz = 2 * (0.2 * 0.2 + 0.1 * 0.1) / 12;
  EXPECT_NEAR(readPath(*c, *s, "r.b.Body_ExternalTorque")[2], 0.05, 1e-15);
  EXPECT_NEAR(readPath(*c, *s, "r.b.Body_ExternalForce")[0], 0, 1e-15);
  EXPECT_NEAR(readPath(*c, *s, "r.b.Body_AngularAcceleration")[2], 0.05 / izz, 1e-9);
  s->run(0.15);
  const std::vector<double> l = readPath(*c, *s, "r.Robot_AngularMomentum");
  const double w = readPath(*c, *s, "r.b.Body_AngularVelocity")[2];
  EXPECT_NEAR(l[2], 0.05 * 0.1, 1e-12);
  EXPECT_NEAR(l[2], izz * w, 1e-12);
  EXPECT_NEAR(l[0], 0, 1e-12);
  EXPECT_NEAR(readPath(*c, *s, "r.b.Body_ExternalTorque")[2], 0, 1e-15);  // the pulse is over
  EXPECT_NEAR(readPath(*c, *s, "r.Robot_KineticEnergy")[0], 0.5 * izz * w * w, 1e-12);
}

TEST(RobotFeatures, EverySchemaFeatureOfModelObjectsIsComputed) {
  // What `chitin check` accepts (the schema) is what the run computes (the registry, with a FeatureRef).
  std::string text = std::string(kFalling) + R"(
ROBOT arm { base = fixed; BODY pedestal { mass = 1 kg; sphere = 1 cm; }
  CHAIN c { LINK l { dh = (alpha = 0, a = 0, d = 0, theta = 0); mass = 1 kg; length = 10 cm;
    CONTACT tip { at = (10 cm, 0, 0); radius = 1 mm; } } } }
CONTROLLER wave { class = "SineGenerator"; }
)";
  const std::string experiment_end = "integrator = rk4; }";
  text.replace(text.find(experiment_end), experiment_end.size(),
               "integrator = rk4; PERTURB push { at = 0; duration = 1 ms; body = ball.b; } }");
  auto c = compileIn(text, "schema_features");
  ASSERT_TRUE(c->experiment) << c->messages();
  int checked = 0;
  for (const Object* o : c->description->names.objects()) {
    if (o->kind != "ROBOT" && o->kind != "BODY" && o->kind != "LINK" && o->kind != "CONTACT" &&
        o->kind != "EXPERIMENT" && o->kind != "CONTROLLER" && o->kind != "PERTURB")
      continue;
    for (const schema::FeatureSpec& f : schema::findBlock(o->kind)->features) {
      const FeatureEntry* e = c->experiment->features.find(o->path + "." + f.name);
      ASSERT_TRUE(e && e->ref) << o->path << "." << f.name << " is in the schema but not computed";
      EXPECT_EQ(e->dim, f.dim) << e->path;
      EXPECT_EQ(static_cast<int>(e->ref->type), static_cast<int>(f.type)) << e->path;
      EXPECT_EQ(sim::componentNames(e->ref->type), schema::featureComponents(f.type)) << e->path;
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

// ---- contacts ----

// A 1 kg box on four contact spheres over the ground; `foot` sets their material.
std::string standing(const std::string& foot, double height) {
  std::string contacts;
  for (const char* at : {"(5 cm, 5 cm, -2 cm)", "(-5 cm, 5 cm, -2 cm)", "(5 cm, -5 cm, -2 cm)", "(-5 cm, -5 cm, -2 cm)"})
    contacts += std::string("CONTACT c") + std::to_string(contacts.size()) + " { at = " + at + "; radius = 1 mm; " +
                foot + " }\n";
  return R"(
MATERIAL floor { stiffness = 1e5 N/m; damping = 800 N*s/m; mu_static = 0.5; mu_dynamic = 0.4; }
MATERIAL pad { stiffness = 2e4 N/m; damping = 300 N*s/m; model = huntcrossley; mu_static = 1.1; mu_dynamic = 0.9;
               adhesion = 0.2 N; }
ENVIRONMENT w { GROUND g { material = floor; } }
ROBOT r { BODY b { mass = 1 kg; box = (12 cm, 12 cm, 2 cm); position = (0.3, -0.2, )" +
         std::to_string(height) + R"(); )" + contacts + R"( } }
EXPERIMENT e { duration = 1 s; timestep = 0.5 ms; }
)";
}

std::string firstContact(const Compiled& c) {
  for (const FeatureEntry& e : c.experiment->features.entries())
    if (e.name == "Contact_Depth") return e.path.substr(0, e.path.size() - std::string(".Contact_Depth").size());
  return "";
}

TEST(ContactFeatures, DepthPositionAndExternalForceAtRest) {
  auto c = compileIn(standing("", 0.1), "contact_rest");
  ASSERT_TRUE(c->experiment) << c->messages();
  const std::string foot = firstContact(*c);
  auto s = makeSimulation(*c->experiment);
  // In the air: depth 0, the position is the sphere's lowest point (centre 2 cm below the body, radius 1 mm).
  EXPECT_EQ(readPath(*c, *s, foot + ".Contact_Depth")[0], 0);
  EXPECT_EQ(readPath(*c, *s, foot + ".Contact_Active")[0], 0);
  EXPECT_NEAR(readPath(*c, *s, foot + ".Contact_Position")[2], 0.1 - 0.02 - 0.001, 1e-15);
  EXPECT_NEAR(readPath(*c, *s, foot + ".Contact_Position")[0], 0.35, 1e-15);
  s->run(1.0);
  // Resting: each sphere carries m g / 4 on a spring of 1e5 N/m.
  EXPECT_NEAR(readPath(*c, *s, foot + ".Contact_Depth")[0], kG / 4 / 1e5, 1e-9);
  const std::vector<double> at = readPath(*c, *s, foot + ".Contact_Position");
  EXPECT_NEAR(at[0], 0.35, 1e-6);
  EXPECT_NEAR(at[2], 0, 1e-15);  // on the ground plane
  EXPECT_NEAR(readPath(*c, *s, "r.b.Body_ExternalForce")[2], kG, 1e-6);
  EXPECT_NEAR(readPath(*c, *s, "r.b.Body_ExternalTorque")[0], 0, 1e-6);
  EXPECT_NEAR(readPath(*c, *s, foot + ".Contact_Force")[2], kG / 4, 1e-6);
}

TEST(ContactMaterial, OwnMaterialCombinesWithTheGrounds) {
  auto c = compileIn(standing("material = pad;", 0.021), "contact_material");
  ASSERT_TRUE(c->experiment) << c->messages();
  EXPECT_FALSE(c->hasMessage("warning")) << c->messages();
  const Model& m = c->experiment->model;
  ASSERT_EQ(m.contact_surface_material.size(), static_cast<std::size_t>(m.ncontact * m.nmaterial));
  int floor = -1;
  for (int i = 0; i < m.nmaterial; ++i)
    if (m.material_name[i] == "floor") floor = i;
  ASSERT_GE(floor, 0);
  const contact::Material& pair = m.terrain.materials[m.contact_surface_material[floor]];
  EXPECT_EQ(m.material_name[m.contact_surface_material[floor]], "pad on floor");
  // docs/contact.md: k in series, damping time weighted by the share of the depth, the softer law,
  // geometric-mean friction, the larger adhesion.
  const double k = 2e4 * 1e5 / 1.2e5;
  EXPECT_NEAR(pair.stiffness, k, 1e-9);
  const double dashpot = k * (5.0 / 6 * 300 / 2e4 + 1.0 / 6 * 800 / 1e5);
  EXPECT_NEAR(pair.tangential_damping, dashpot, 1e-9);
  EXPECT_NEAR(dashpot, 230.5555555555, 1e-8);
  EXPECT_EQ(pair.model, contact::NormalModel::HuntCrossley);
  EXPECT_NEAR(pair.damping, dashpot / (k * 0.01), 1e-12);
  EXPECT_NEAR(pair.mu_static, std::sqrt(1.1 * 0.5), 1e-15);
  EXPECT_NEAR(pair.mu_dynamic, std::sqrt(0.9 * 0.4), 1e-15);
  EXPECT_EQ(pair.adhesion, 0.2);
  // At rest each foot sinks m g / (4 k) with the combined stiffness, 6 times deeper than on bare floor.
  auto s = makeSimulation(*c->experiment);
  s->run(3.0);  // the combined law is Hunt-Crossley, lightly damped at this depth
  EXPECT_NEAR(readPath(*c, *s, firstContact(*c) + ".Contact_Depth")[0], kG / 4 / k, 1e-9);
}

// ---- components ----

TEST(Components, ControllerInputsReadOneComponent) {
  auto d = compileIn(standing("", 0.0205) + R"(
CONTROLLER pd { class = "SimplePD"; kp = 0;
  INPUTVAR angle { feature = r.b.Body_Position.z; }
  INPUTVAR goal { feature = r.b.Body_Velocity.norm; }
  INPUTVAR velocity { feature = r.Robot_KineticEnergy; } }
)",
                     "components");
  ASSERT_TRUE(d->experiment) << d->messages();
  auto s = makeSimulation(*d->experiment);
  for (int k = 0; k < 20; ++k) s->tick();
  const std::vector<double> position = readPath(*d, *s, "r.b.Body_Position");
  const std::vector<double> velocity = readPath(*d, *s, "r.b.Body_Velocity");
  const double kinetic = readPath(*d, *s, "r.Robot_KineticEnergy")[0];
  // The inputs delivered this tick were read at the start of the tick, before the last step.
  s->tick();
  EXPECT_EQ(readPath(*d, *s, "pd.angle.Input_Value")[0], position[2]);
  EXPECT_DOUBLE_EQ(readPath(*d, *s, "pd.goal.Input_Value")[0],
                   std::sqrt(velocity[0] * velocity[0] + velocity[1] * velocity[1] + velocity[2] * velocity[2]));
  EXPECT_EQ(readPath(*d, *s, "pd.velocity.Input_Value")[0], kinetic);
  EXPECT_GT(kinetic, 0);  // it is still settling onto the ground
}

TEST(Components, LogWritesComponentColumns) {
  std::string text = standing("", 0.0205);
  text.replace(text.find("EXPERIMENT e { duration = 1 s;"), std::string("EXPERIMENT e { duration = 1 s;").size(),
               "EXPERIMENT e { duration = 0.05 s; LOG l { file = \"c.csv\"; interval = 5 ms; record = "
               "r.b.Body_Position, r.b.Body_Position.z, r.b.Body_Velocity.norm, r.b.Body_Orientation.w, "
               "r.b.*.Contact_Force.z; }");
  auto c = compileIn(text, "component_log");
  ASSERT_TRUE(c->experiment) << c->messages();
  auto s = makeSimulation(*c->experiment);
  s->run();
  s->finish();
  const Table t = readCsv(c->experiment->spec.logs[0].file);
  ASSERT_GT(t.rows.size(), 5u);
  for (const auto& row : t.rows) {
    EXPECT_EQ(row[t.column("r.b.Body_Position.z")], row[3]);  // the vec3's own z column
    EXPECT_GE(row[t.column("r.b.Body_Velocity.norm")], 0);
    EXPECT_NEAR(row[t.column("r.b.Body_Orientation.w")], 1, 1e-6);
  }
  EXPECT_EQ(t.columns.size(), 1u + 3 + 1 + 1 + 1 + 4);
}

TEST(Components, ErrorsNameTheValidComponents) {
  auto scalar = compileIn(twoJoints(R"(
CONTROLLER pd { class = "SimplePD"; INPUTVAR angle { feature = r.arm.a.Joint_Angle.x; }
  INPUTVAR goal { feature = r.arm.a.Joint_GoalAngle; } OUTPUTVAR torque { feature = r.arm.a.Joint_Torque; } })"),
                          "component_of_scalar");
  EXPECT_FALSE(scalar->experiment);
  EXPECT_TRUE(scalar->hasMessage("'Joint_Angle' of LINK 'r.arm.a' is a scalar: it has no component 'x'"))
      << scalar->messages();
  auto unknown = compileIn(twoJoints(R"(
CONTROLLER pd { class = "SimplePD"; INPUTVAR angle { feature = r.arm.a.Link_Position.q; }
  INPUTVAR goal { feature = r.arm.a.Joint_GoalAngle; } OUTPUTVAR torque { feature = r.arm.a.Joint_Torque; } })"),
                           "unknown_component");
  EXPECT_FALSE(unknown->experiment);
  EXPECT_TRUE(unknown->hasMessage("'q' is not a component of 'Link_Position' (a vec3)")) << unknown->messages();
  EXPECT_TRUE(unknown->hasMessage("its components: 'x', 'y', 'z' and 'norm'")) << unknown->messages();
  auto whole = compileIn(twoJoints(R"(
CONTROLLER pd { class = "SimplePD"; INPUTVAR angle { feature = r.arm.a.Link_Position; }
  INPUTVAR goal { feature = r.arm.a.Joint_GoalAngle; } OUTPUTVAR torque { feature = r.arm.a.Joint_Torque; } })"),
                         "whole_vector_input");
  EXPECT_FALSE(whole->experiment);
  EXPECT_TRUE(whole->hasMessage("'r.arm.a.Link_Position' is a vec3; controller ports are scalars"))
      << whole->messages();
  EXPECT_TRUE(whole->hasMessage("read one component: 'r.arm.a.Link_Position.x'")) << whole->messages();
}

// ---- LOG mode = mean ----

const char* kMeanLogs = R"(
ROBOT r { base = fixed; BODY b { mass = 1 kg; sphere = 1 cm; } }
CONTROLLER wave { class = "SineGenerator"; amplitude = 1; frequency = 7 Hz; }
EXPERIMENT m { duration = 0.2 s; timestep = 1 ms;
  LOG mean { file = "mean.csv"; interval = 5 ms; mode = mean; record = m.Experiment_Time, wave.y; }
  LOG sample { file = "sample.csv"; interval = 5 ms; record = m.Experiment_Time, wave.y; } }
)";

TEST(LogMean, MeanOfTimeAndOfASine) {
  auto c = compileIn(kMeanLogs, "log_mean");
  ASSERT_TRUE(c->experiment) << c->messages();
  auto s = makeSimulation(*c->experiment);
  s->run();
  s->finish();
  const Table mean = readCsv(c->experiment->spec.logs[0].file);
  const Table sample = readCsv(c->experiment->spec.logs[1].file);
  ASSERT_EQ(mean.rows.size(), 41u);  // t = 0, 5 ms, ..., 200 ms
  ASSERT_EQ(sample.rows.size(), mean.rows.size());
  const double h = 1e-3, w = 2 * M_PI * 7;
  const int n = 5;
  // The row at t = 0 holds the values at 0, as a sampled log's.
  EXPECT_EQ(mean.rows[0], sample.rows[0]);
  for (std::size_t r = 1; r < mean.rows.size(); ++r) {
    const double t = mean.rows[r][0];
    EXPECT_NEAR(t, r * n * h, 1e-12);
    // The values after the ticks ending at t - 4h, ..., t: times t - 4h ... t, mean t - 2h.
    EXPECT_NEAR(mean.rows[r][1], t - (n - 1) * h / 2, 1e-12);
    // After the tick ending at t_j = j h, the generator's output is the one its step at (j - 1) h made:
    // sum_{m = M}^{M + n - 1} sin(w m h) = sin(w h (M + (n - 1)/2)) sin(n w h / 2) / sin(w h / 2), M = t/h - n.
    const double first = std::round(t / h) - n;
    const double closed = std::sin(w * h * (first + (n - 1) / 2.0)) * std::sin(n * w * h / 2) / std::sin(w * h / 2) / n;
    EXPECT_NEAR(mean.rows[r][2], closed, 1e-12) << "t = " << t;
    EXPECT_NE(mean.rows[r][2], sample.rows[r][2]);
  }
}

TEST(LogMean, UnknownModeIsAnError) {
  std::string text = kMeanLogs;
  text.replace(text.find("mode = mean"), 11, "mode = average");
  auto c = compileIn(text, "log_mode_error");
  EXPECT_FALSE(c->experiment);
  EXPECT_TRUE(c->hasMessage("average")) << c->messages();
}

// ---- another controller's ports ----

TEST(ControllerPorts, AWiredOutputOrInputOfAnotherControllerIsReadableByName) {
  auto c = compileText(twoJoints(R"(
CONTROLLER wave { class = "SineGenerator"; amplitude = 0.3; frequency = 2 Hz;
  OUTPUTVAR y { feature = r.arm.b.Joint_GoalAngle; delay = 2 ms; } }
CONTROLLER pd { class = "SimplePD"; kp = 2;
  INPUTVAR angle { feature = r.arm.a.Joint_Angle; delay = 1 ms; }
  INPUTVAR goal { feature = wave.y; }
  OUTPUTVAR torque { feature = r.arm.a.Joint_Torque; } }
CONTROLLER watch { class = "SimplePD"; kp = 0;
  INPUTVAR angle { feature = pd.angle; }
  INPUTVAR goal { feature = wave.amplitude; } }
)"));
  ASSERT_TRUE(c->experiment) << c->messages();
  auto s = makeSimulation(*c->experiment);
  for (int k = 0; k < 40; ++k) s->tick();
  // `wave.y` is the raw output (as wave.y.Output_Value before its channel's delay), `pd.angle` the delivered input.
  EXPECT_NE(readPath(*c, *s, "wave.y.Output_Value")[0], 0);
  control::Scheduler& sched = *c->experiment->schedulers.back();
  EXPECT_EQ(readPath(*c, *s, "pd.goal.Input_Value")[0], *sched.port(sched.find("wave"), "y"));
  EXPECT_EQ(readPath(*c, *s, "watch.goal.Input_Value")[0], 0.3);
  EXPECT_TRUE(std::isfinite(readPath(*c, *s, "watch.angle.Input_Value")[0]));
}

}  // namespace
}  // namespace chitin::model::test
