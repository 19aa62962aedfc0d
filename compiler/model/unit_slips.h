// Internal to the model compiler: numbers that are valid but almost certainly
// a forgotten or wrong unit (`const HIP0 = 30;` meant as degrees). Bare numbers
// (no unit anywhere in their derivation, Value::bare) are taken as SI, which is
// right for `samplerate = 0.001;` and wrong for `initial = 30;`.
#pragma once

#include <string>

#include "model/context.h"

namespace chitin::model {

/// Warns when `v`, where an angle is expected (`what`: "'initial' of LINK 'a'"),
/// is a bare number of magnitude above 2 pi: "did you mean '30 deg'?".
void warnBareAngle(Context& c, const Object& o, const Value& v, const std::string& what);

/// A LINK whose `initial` lies outside its `limits` is an error at `initial`,
/// naming the limits in degrees (revolute) or in the unit they were written in.
void checkInitialWithinLimits(Context& c, const BodyPlan& p);

/// Warns when the period `property` of `o` (a CONTROLLER's or channel's
/// samplerate, a LOG's interval) is a bare number longer than the experiment
/// (its written duration, not --duration): "did you mean 'N Hz'?".
void warnPeriodLongerThanRun(Context& c, const Object& o, const std::string& property);

/// For an error about the period `samplerate` of `o`: when it is shorter than
/// the time step, a note that nothing runs more often than once per step.
void notePeriodShorterThanStep(const Context& c, const Object& o, Diagnostic& d);

}  // namespace chitin::model
