// A user controller given as C++ source (`source = "scale_and_count.cpp";`):
// `chitin run` compiles it with the JIT, `chitin build` into the executable
// (tests/jit, tests/backend). Includes a header next to it, as users' sources do.
#include "scale_and_count_helpers.h"

namespace user {

// out = gain * in + 0.001 * count, where count is the number of invocations so far.
class SourceScaleAndCount : public chitin::Controller {
 public:
  void declare(chitin::Declarations& d) override {
    d.parameter("gain", gain_, 2.0, "1", "scale factor");
    d.input("in", in_, "1");
    d.output("out", out_, "1");
  }
  void init() override { count_ = 0; }
  void step(double, double) override { out_ = scaled(gain_, in_) + 0.001 * static_cast<double>(count_++); }

 private:
  double gain_ = 0, in_ = 0, out_ = 0;
  long count_ = 0;
};

}  // namespace user

CHITIN_REGISTER_CONTROLLER(user::SourceScaleAndCount, "SourceScaleAndCount")
