// Gait patterns: the phase lag of every leg, in cycles, for the leg-based
// standard controllers (HopfCPG, TripodGait). One table, shared by them.
//
// Legs are numbered front to back, left then right: index 2k is the left leg
// of segment k+1 (L1, L2, ...), 2k+1 the right one (R1, R2, ...). A quadruped
// is L1 R1 L2 R2 = left fore, right fore, left hind, right hind.
//
// lag d_i: leg i goes through any given point of its cycle (say, touch-down)
// d_i cycles after leg 0 does. Leg 0 has lag 0.
//
// Quadrupeds (Hildebrand's classification of symmetrical and asymmetrical
// gaits: M. Hildebrand, "Symmetrical gaits of horses", Science 150, 1965;
// "The quadrupedal gaits of vertebrates", BioScience 39, 1989):
//   trot  0, 1/2, 1/2, 0      diagonal pairs (LF+RH, RF+LH) together, pairs half a cycle apart
//   pace  0, 1/2, 0, 1/2      lateral pairs (LF+LH, RF+RH) together, half a cycle apart
//   bound 0, 0, 1/2, 1/2      fore pair together, hind pair together, half a cycle apart
//   walk  0, 1/2, 3/4, 1/4    lateral-sequence walk: LF, RH, RF, LH, a quarter cycle apart
// Hexapods (the insect gaits of D. M. Wilson, "Insect walking", Annual Review
// of Entomology 11, 1966; legs L1 R1 L2 R2 L3 R3):
//   tripod   0, 1/2, 1/2, 0, 0, 1/2            {L1, R2, L3} and {R1, L2, R3} alternate
//   tetrapod 2/3, 0, 1/3, 2/3, 0, 1/3          pairs {L3, R1}, {L2, R3}, {L1, R2} a third apart
//   wave     1/3, 5/6, 1/6, 2/3, 0, 1/2        one leg at a time, back to front on each side,
//                                              the right side half a cycle after the left
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace chitin::stdlib {

struct GaitPattern {
  const char* name;
  std::vector<double> lags;  // cycles, in [0, 1), one per leg
};

/// Every named pattern, quadrupeds first.
const std::vector<GaitPattern>& gaitPatterns();
/// The pattern called `name`, or nullptr.
const GaitPattern* findGaitPattern(std::string_view name);
/// The names of the patterns, in table order.
std::vector<std::string> gaitPatternNames();
/// "L1", "R1", "L2", ... for leg index i.
std::string legName(int leg);

/// The lags of a leg controller's shape: `pattern` (a name, "" if not given)
/// or `phases` (lags in cycles, empty if not given) for `legs` legs. Throws
/// ShapeError naming the parameter at fault: both given, a count that does
/// not match legs, a lag outside [0, 1). Returns an empty list if neither is given.
std::vector<double> shapeLags(const char* controller, int legs, const std::string& pattern,
                              const std::vector<double>& phases);

}  // namespace chitin::stdlib
