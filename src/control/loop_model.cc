#include "control/loop_model.h"

namespace sliderlab::control {

namespace {

const Polynomial kS{0.0, 1.0};

}  // namespace

LoopModel LoopModel::with_gain(double k) const {
  LoopModel out = *this;
  out.num = num * k;
  return out;
}

void set_two_mass_compliance(PlantModel& plant, double motor_mass, double load_mass,
                             double stiffness, double damping, bool encoder_on_load) {
  const double reduced = motor_mass * load_mass / (motor_mass + load_mass);
  plant.compliance_num =
      encoder_on_load ? Polynomial{stiffness, damping} : Polynomial{stiffness, damping, load_mass};
  plant.compliance_den = Polynomial{stiffness, damping, reduced};
}

LoopModel smith_velocity_loop(const TransferFunction& c0v, const PlantModel& plant) {
  const QuasiPolynomial n(c0v.num);
  // the plant integrator and H's denominator times the controller's characteristic
  // d + n (1 - e^{-Td^ s})/s
  return {.name = "velocity",
          .num = QuasiPolynomial(c0v.num * plant.compliance_num * (plant.model_mass / plant.mass),
                                 plant.delay),
          .den = ((QuasiPolynomial(c0v.den * kS) + n - n.delayed(plant.model_delay)) *
                  QuasiPolynomial(plant.compliance_den))
                     .pruned(),
          .description = "L_v = C_v P, C_v = M^ C0v / (1 + C0v (1 - e^{-Td^ s})/s)"};
}

LoopModel smith_position_loop(const TransferFunction& c0p, const TransferFunction& c0v,
                              const TransferFunction& t0v, const PlantModel& plant) {
  const QuasiPolynomial inner = smith_velocity_loop(c0v, plant).characteristic();
  const Polynomial& tn = t0v.num;
  const Polynomial& td = t0v.den;
  // C0p's d_p and one copy of T0v's t_d times (1 + C0p (1 - T0v e^{-Td^ s})/s), times s:
  // the position integrator
  const QuasiPolynomial controller = QuasiPolynomial(c0p.den * td * kS) +
                                     QuasiPolynomial(c0p.num * td) -
                                     QuasiPolynomial(c0p.num * tn, plant.model_delay);
  return {.name = "position",
          .num = QuasiPolynomial(
              c0p.num * td * c0v.num * plant.compliance_num * (plant.model_mass / plant.mass),
              plant.delay),
          .den = (controller * inner).pruned(),
          .hidden_modes = td,
          .description = "L_p = C_p T_v / s, C_p = C0p / (1 + C0p (1 - T0v e^{-Td^ s})/s)"};
}

LoopModel classical_velocity_loop(const TransferFunction& cv, double scale,
                                  const PlantModel& plant) {
  return {.name = "velocity",
          .num = QuasiPolynomial(cv.num * plant.compliance_num * scale, plant.delay),
          .den = QuasiPolynomial(cv.den * kS * plant.compliance_den * plant.mass),
          .description = "L_v = C_v P, C_v = scale C(s)"};
}

LoopModel classical_position_loop(const TransferFunction& cp, const TransferFunction& cv,
                                  double scale, const PlantModel& plant) {
  const QuasiPolynomial inner = classical_velocity_loop(cv, scale, plant).characteristic();
  return {.name = "position",
          .num = QuasiPolynomial(cp.num * cv.num * plant.compliance_num * scale, plant.delay),
          .den = QuasiPolynomial(cp.den * kS) * inner,
          .description = "L_p = C_p T_v / s"};
}

LoopModel classical_actuator_loop(const TransferFunction& cp, const TransferFunction& cv,
                                  double scale, const PlantModel& plant) {
  return {.name = "actuator",
          .num = QuasiPolynomial(cv.num * plant.compliance_num * scale * (cp.den * kS + cp.num),
                                 plant.delay),
          .den = QuasiPolynomial(cv.den * kS * plant.compliance_den * plant.mass * cp.den * kS),
          .description = "L_u = C_v P (1 + C_p/s)"};
}

}  // namespace sliderlab::control
