// Dahl's general form (2.6): dF/dx = sigma0 |1 - F sgn(v)/a_c|^i sgn(1 - F sgn(v)/a_c);
// i = 1 is (2.7). The implementation is dahl.cc's, exact for every i.
#include "friction/dahl.h"
#include "friction/registry.h"

namespace sliderlab::friction {

ModelInfo dahl_general_model_info() {
  return {"dahl_general",
          "Dahl, general form (2.6): dF/dx = sigma0 |1 - F sgn(v)/a_c|^i sgn(1 - F sgn(v)/a_c)",
          {shared_parameter("sigma0"), shared_parameter("a_c"), shared_parameter("i")},
          false,
          [](const ParameterValues& p, ZeroSpeedMode) {
            return make_dahl(p.at("sigma0"), p.at("a_c"), p.at("i"));
          }};
}

}  // namespace sliderlab::friction
