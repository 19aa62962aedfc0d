// Compiles, but forgets CHITIN_REGISTER_CONTROLLER.
#include "chitin/controller.h"

namespace user {
class Forgotten : public chitin::Controller {
 public:
  void declare(chitin::Declarations&) override {}
  void step(double, double) override {}
};
}  // namespace user
