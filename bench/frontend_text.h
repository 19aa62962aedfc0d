// The text the front-end benchmarks parse: a generated description of about
// `target_lines` lines, written like the language sketch (robots with six
// three-link legs, DH tuples, controller stubs with channels).
#pragma once

#include <algorithm>
#include <string>

namespace chitin_bench {

// One robot is 40 lines: a body, six explicit three-link legs, a PD controller
// with two inputs and an output. Robots are numbered so every name is unique.
inline void appendRobot(std::string& out, int i) {
  const std::string r = "bot" + std::to_string(i);
  out += "ROBOT " + r + " {\n";
  out += "  BODY base { mass = 1 kg; box = (30 cm, 12 cm, 5 cm); position = (0, 0, 9 cm); }\n";
  for (int leg = 0; leg < 6; ++leg) {
    const std::string side = leg < 3 ? "1" : "-1";
    out += "  CHAIN leg" + std::to_string(leg) + " { attach = (" + std::to_string(leg % 3 * 12 - 12) +
           " cm, " + side + " * 6 cm, 0); orient = rpy(0, 0, " + side + " * 90 deg);\n";
    out += "    LINK coxa  { dh = (alpha = 0, a = 0, d = 0, theta = 0); mass = 20 g; length = COXA; }\n";
    out += "    LINK femur { dh = (alpha = 90 deg, a = COXA, d = 0, theta = 0); mass = 40 g; limits = (-60 deg, 60 deg); length = FEMUR; }\n";
    out += "    LINK tibia { dh = (0, FEMUR, 0, -90 deg); mass = 30 g; length = FEMUR; CONTACT foot { at = (10 cm, 0, 0); radius = 5 mm; } }\n";
    out += "  }\n";
  }
  out += "  CONTROLLER brain { class = \"SimplePD\"; samplerate = 1 ms; kp = 2.0; kd = 0.05;\n";
  out += "    INPUTVAR angle { feature = leg0.femur.Joint_Angle; samplerate = 2 ms; delay = 4 ms; noisemodel = gaussian; noiseamplitude = 0.1; }\n";
  out += "    INPUTVAR goal  { feature = leg0.femur.Joint_GoalAngle; }\n";
  out += "    OUTPUTVAR torque { feature = leg0.femur.Joint_Torque; delay = 1 ms; }\n";
  out += "  }\n";
  out += "  SENSOR strain { class = \"IMU\"; link = leg1.femur; at = (2 cm, 0, 0); }\n";
  out += "  // " + r + " ends here\n";
  out += "}\n";
  out += "\n";
}

inline std::string generate(int target_lines, int* lines_out) {
  std::string out = "// generated benchmark description\nconst COXA = 3 cm;\nconst FEMUR = 8 cm;\n\n";
  out += "MATERIAL rubber { stiffness = 2e4 N/m; damping = 300 N*s/m; }\n";
  out += "ENVIRONMENT world { GROUND ground { material = rubber; } }\n";
  int robots = 0;
  // Lines are counted incrementally: only the text appended since the last count
  // is scanned (counting the whole string each time made setup quadratic).
  std::size_t counted_to = 0;
  int counted = 0;
  auto lines = [&] {
    counted += static_cast<int>(std::count(out.begin() + static_cast<std::ptrdiff_t>(counted_to), out.end(), '\n'));
    counted_to = out.size();
    return counted;
  };
  while (lines() + 12 < target_lines) appendRobot(out, robots++);
  out += "EXPERIMENT walk { duration = 10 s; timestep = 0.1 ms;\n";
  out += "  LOG joints { file = \"j.csv\"; record = bot0.*.femur.Joint_Angle, bot1.*.tibia.foot.Contact_Force; }\n";
  out += "  PERTURB kick { at = 1 s; duration = 10 ms; body = bot0.base; force = (0, 1, 0); }\n";
  out += "}\n";
  while (lines() < target_lines) out += "// padding\n";
  *lines_out = lines();
  return out;
}

}  // namespace chitin_bench
