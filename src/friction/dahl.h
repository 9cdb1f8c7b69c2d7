// Dahl's model in its general form (2.6), shared by the dahl (i = 1) and dahl_general models.
#pragma once

#include <memory>

#include "friction/coefficient.h"
#include "friction/friction_model.h"

namespace sliderlab::friction {

// sigma0 in N/m, a_c in N, exponent i dimensionless (>= 0).
std::unique_ptr<FrictionModel> make_dahl(Coefficient sigma0, Coefficient a_c, Coefficient exponent);

// w = 1 - F sgn(v)/a_c after a displacement with sigma0 d / a_c = cd (>= 0) in the
// direction of motion, from dw/dx = -(sigma0/a_c) |w|^i sgn(w): the exact flow of (2.6).
double dahl_relax(double w, double cd, double exponent);

}  // namespace sliderlab::friction
