// A user controller compiled into its own shared library, loaded by
// control_registry_test through ControllerRegistry::loadPlugin.
#include <istream>
#include <ostream>

#include "chitin/controller.h"

namespace user {

// out = gain * in + count, where count is the number of invocations so far.
class ScaleAndCount : public chitin::Controller {
 public:
  void declare(chitin::Declarations& d) override {
    d.parameter("gain", gain_, 2.0, "1", "scale factor");
    d.input("in", in_, "1");
    d.output("out", out_, "1");
  }
  void init() override { count_ = 0; }
  void step(double, double) override { out_ = gain_ * in_ + count_++; }
  void saveState(std::ostream& out) const override { out << count_; }
  void loadState(std::istream& in) override { in >> count_; }

 private:
  double gain_ = 0, in_ = 0, out_ = 0;
  long count_ = 0;
};

class Constant : public chitin::Controller {
 public:
  void declare(chitin::Declarations& d) override {
    d.parameter("value", value_, 7.0);
    d.output("out", out_);
  }
  void step(double, double) override { out_ = value_; }

 private:
  double value_ = 0, out_ = 0;
};

}  // namespace user

CHITIN_REGISTER_CONTROLLER(user::ScaleAndCount, "TestScaleAndCount")
CHITIN_REGISTER_CONTROLLER(user::Constant, "TestConstant")
