#include "gait_patterns.h"

#include "chitin/controller.h"

namespace chitin::stdlib {

const std::vector<GaitPattern>& gaitPatterns() {
  static const std::vector<GaitPattern> patterns = {
      //           L1       R1       L2       R2       L3   R3
      {"trot", {0.0, 0.5, 0.5, 0.0}},
      {"pace", {0.0, 0.5, 0.0, 0.5}},
      {"bound", {0.0, 0.0, 0.5, 0.5}},
      {"walk", {0.0, 0.5, 0.75, 0.25}},
      {"tripod", {0.0, 0.5, 0.5, 0.0, 0.0, 0.5}},
      {"tetrapod", {2.0 / 3, 0.0, 1.0 / 3, 2.0 / 3, 0.0, 1.0 / 3}},
      {"wave", {2.0 / 6, 5.0 / 6, 1.0 / 6, 4.0 / 6, 0.0, 3.0 / 6}},
  };
  return patterns;
}

const GaitPattern* findGaitPattern(std::string_view name) {
  for (const GaitPattern& p : gaitPatterns())
    if (name == p.name) return &p;
  return nullptr;
}

std::vector<std::string> gaitPatternNames() {
  std::vector<std::string> out;
  for (const GaitPattern& p : gaitPatterns()) out.emplace_back(p.name);
  return out;
}

std::string legName(int leg) { return (leg % 2 == 0 ? "L" : "R") + std::to_string(leg / 2 + 1); }

std::vector<double> shapeLags(const char* controller, int legs, const std::string& pattern,
                              const std::vector<double>& phases) {
  const std::string who = controller;
  if (!pattern.empty() && !phases.empty())
    throw ShapeError("phases", who + ": give either pattern or phases, not both");
  if (!pattern.empty()) {
    const GaitPattern* p = findGaitPattern(pattern);
    if (p == nullptr) throw ShapeError("pattern", who + ": unknown pattern '" + pattern + "'");
    if (static_cast<int>(p->lags.size()) != legs)
      throw ShapeError("pattern", who + ": pattern '" + pattern + "' is for " + std::to_string(p->lags.size()) +
                                      " legs, but legs = " + std::to_string(legs));
    return p->lags;
  }
  if (phases.empty()) return {};
  if (static_cast<int>(phases.size()) != legs)
    throw ShapeError("phases", who + ": phases gives " + std::to_string(phases.size()) + " lags, but legs = " +
                                   std::to_string(legs) + " (one lag per leg, in cycles)");
  for (double d : phases)
    if (!(d >= 0 && d < 1))
      throw ShapeError("phases", who + ": every phase lag must be in [0, 1) cycles, got " + std::to_string(d));
  return phases;
}

}  // namespace chitin::stdlib
