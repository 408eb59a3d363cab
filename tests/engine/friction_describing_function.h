// The describing function of a Jenkins element (slip force f_s, contact stiffness k_t) driven at
// x = X sin(omega t), written out from its hysteresis loop independently of the engine: the first
// harmonic of its force is K_eq x + C_eq x' with, for k_t X > f_s and cos(theta) = 1 - 2 f_s /
// (k_t X),
//   K_eq = (k_t / pi) (theta - sin(2 theta) / 2),  C_eq omega = 4 f_s (1 - f_s / (k_t X)) / (pi X),
// and K_eq = k_t, C_eq = 0 while it sticks (k_t X <= f_s).
#pragma once

#include <cmath>

#include "indicial/cascade.h"

namespace indicial::test {

struct JenkinsDescribingFunction {
  double stiffness = 0.0;                // K_eq
  double damping_times_frequency = 0.0;  // C_eq omega
};

inline JenkinsDescribingFunction describing_function(double slip_force, double contact_stiffness,
                                                     double amplitude) {
  const double ratio = slip_force / (contact_stiffness * amplitude);
  if (ratio >= 1.0) return {contact_stiffness, 0.0};
  const double theta = std::acos(1.0 - 2.0 * ratio);
  return {contact_stiffness / kPi * (theta - 0.5 * std::sin(2.0 * theta)),
          4.0 * slip_force * (1.0 - ratio) / (kPi * amplitude)};
}

}  // namespace indicial::test
