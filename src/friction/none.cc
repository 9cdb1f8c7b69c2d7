// No friction: F = 0 (the thesis' "no friction" case).
#include "friction/registry.h"

namespace sliderlab::friction {
namespace {

class NoFriction final : public FrictionModel {
 public:
  double force(const FrictionInput&) override { return 0.0; }
};

}  // namespace

ModelInfo none_model_info() {
  return {"none", "no friction, F = 0", {}, false, [](const ParameterValues&, ZeroSpeedMode) {
            return std::make_unique<NoFriction>();
          }};
}

}  // namespace sliderlab::friction
