// A user controller given to chitin as C++ source (`source = "...";`), compiled
// by the in-process JIT. Includes a header next to it, as users' sources do.
#include "scale_and_count_helpers.h"

namespace user {

// out = gain * in + count, where count is the number of invocations so far.
class JitScaleAndCount : public chitin::Controller {
 public:
  void declare(chitin::Declarations& d) override {
    d.parameter("gain", gain_, 2.0, "1", "scale factor");
    d.input("in", in_, "1");
    d.output("out", out_, "1");
  }
  void init() override { count_ = 0; }
  void step(double, double) override { out_ = scaled(gain_, in_) + count_++; }

 private:
  double gain_ = 0, in_ = 0, out_ = 0;
  long count_ = 0;
};

}  // namespace user

CHITIN_REGISTER_CONTROLLER(user::JitScaleAndCount, "JitScaleAndCount")
