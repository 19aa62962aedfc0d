// StanceSwingReflex: a reflex-based walking controller for six legs (or any
// even number with `legs`). Each leg runs a stance/swing state machine driven
// by its foot contact and its coxa angle; Cruse's coordination rules 1-3
// between neighbouring legs are an option. The outputs are goal angles for
// joint position controllers (e.g. SimplePD) and the leg states.
//
// Legs (port prefix): L1 R1 L2 R2 ... (front to hind). Shape parameter
// legs = 6 (even, 2..12; set in the stub, fixed for the run). Neighbours are
// ipsilateral only: L1-L2-L3 and R1-R2-R3 (the anterior neighbour of L2 is L1,
// its posterior neighbour L3); no contralateral coupling. There is no phase
// pattern: the coordination emerges from the reflexes and the rules.
//
// Coordinates: q = side_sign * <leg>_angle (side_sign = left_sign or
// right_sign) so that q grows with protraction (foot forward); aep > pep are
// the anterior and posterior extreme positions in q. Goal angles are mapped
// back with the same sign.
//
// State machine (per leg, evaluated at each invocation on that invocation's
// inputs; legs are updated front to back, L1 R1 L2 R2 L3 R3; rules 2 and 3 use
// the states of the previous invocation, rule 1 the anterior leg's state after
// its own update in this invocation):
//   stance -> swing  when q <= pep_eff and the leg is not inhibited (rule 1)
//   swing  -> stance when <leg>_contact > contact_threshold and the swing has
//                    lasted at least min_swing (ignores the contact at lift-off)
// Goals:
//   stance: coxa goal starts at q at touch-down (or at the first invocation)
//           and moves back at stance_speed, not below min_coxa; femur =
//           femur_offset, tibia = tibia_offset.
//   swing:  coxa goal starts at q at lift-off and moves forward at swing_speed
//           up to aep; femur = femur_offset + lift and tibia = tibia_offset +
//           tibia_lift while q < aep - lower_margin, then back to the offsets
//           (the foot is lowered until it touches the ground).
// The goals written at time t are then advanced by the controller period.
//
// Coordination (coordination = 1; otherwise pep_eff = pep and nothing inhibits):
//   rule 1: while a leg's anterior neighbour is in swing (including a swing
//           that starts in this same invocation), the leg cannot start its
//           swing (a hard gate, not a shift of its PEP): the leg stays in
//           stance past pep, its coxa goal continues back to min_coxa; it may
//           lift off in the invocation in which the anterior leg touches down.
//           Enabled by rule1 != 0.
//   rule 2: for rule2_duration after a leg touches down (swing -> stance), the
//           PEP of its anterior neighbour is raised by rule2_shift, so that leg
//           starts its swing earlier (further forward).
//   rule 3: while a leg is in stance, the PEP of its anterior neighbour is
//           raised by rule3_gain * progress, progress = (aep - q_post) / (aep - pep)
//           clamped to [0, 1] (0 at the AEP, 1 at the PEP): the further the
//           posterior leg is through its stance, the earlier the anterior leg
//           starts its swing.
//   pep_eff = pep + rule2 term + rule3 term (both from the posterior neighbour).
//
// Parameters: aep [rad] = 0.2, pep [rad] = -0.2, stance_speed [rad/s] = 0.5,
//   swing_speed [rad/s] = 3, lift [rad] = 0.3, femur_offset [rad] = 0,
//   tibia_offset [rad] = 0, tibia_lift [rad] = 0, lower_margin [rad] = 0.05,
//   contact_threshold [1] = 0.5, min_swing [s] = 0.05, min_coxa [rad] = -0.5,
//   left_sign [1] = 1, right_sign [1] = 1, coordination [1] = 0, rule1 [1] = 1,
//   rule2_shift [rad] = 0.1, rule2_duration [s] = 0.1, rule3_gain [rad] = 0.1.
// Inputs per leg: <leg>_contact [1] (contact flag or force), <leg>_angle [rad]
//   (measured coxa angle).
// Outputs per leg: <leg>_coxa, <leg>_femur, <leg>_tibia [rad] (goal angles),
//   <leg>_swing [1] (1 swing, 0 stance), <leg>_pep [rad] (pep_eff, in q).
// Saved state: per leg the state, swing time, time since touch-down, coxa goal.
#pragma once

#include <array>

#include "chitin/controller.h"

namespace chitin::stdlib {

class StanceSwingReflex : public Controller {
 public:
  static constexpr int kLegs = 6;  // the default number of legs
  static constexpr int kMaxLegs = 12;
  static int anterior(int leg);  // -1 for front legs
  int posterior(int leg) const;  // -1 for hind legs

  void declareShape(ShapeDeclarations& s) override;
  void declare(Declarations& d) override;
  void init() override;
  void step(double t, double period) override;
  void saveState(std::ostream& out) const override;
  void loadState(std::istream& in) override;

 private:
  double side(int leg) const { return leg % 2 == 0 ? left_sign_ : right_sign_; }

  int legs_ = kLegs;
  double aep_ = 0.2, pep_ = -0.2, stance_speed_ = 0.5, swing_speed_ = 3, lift_ = 0.3;
  double femur_offset_ = 0, tibia_offset_ = 0, tibia_lift_ = 0, lower_margin_ = 0.05;
  double contact_threshold_ = 0.5, min_swing_ = 0.05, min_coxa_ = -0.5;
  double left_sign_ = 1, right_sign_ = 1;
  double coordination_ = 0, rule1_ = 1, rule2_shift_ = 0.1, rule2_duration_ = 0.1, rule3_gain_ = 0.1;

  std::array<double, kMaxLegs> contact_{}, angle_{};
  std::array<double, kMaxLegs> coxa_{}, femur_{}, tibia_{}, swing_out_{}, pep_out_{};

  // State.
  bool started_ = false;
  std::array<bool, kMaxLegs> swing_{};
  std::array<double, kMaxLegs> swing_time_{}, since_touchdown_{}, goal_{};
};

}  // namespace chitin::stdlib
