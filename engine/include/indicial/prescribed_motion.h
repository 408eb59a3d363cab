// Aerodynamic forces for prescribed blade motion (SPEC section 7), no structural model.
//
// Every blade's h(t), alpha(t) sampled on one uniform grid t_i = i * time_step, i = 0..N-1
// (N >= 4). Derivatives come from a not-a-knot cubic spline through the samples (h' and h'' at
// the samples, the spline between them); the lag states are integrated with RK4 with the spline
// as input. Start of motion as in the marcher: steady flow around the blades held at their first
// samples (pitching lag states y = alpha0 / mu, bending ones 0); a non-zero initial velocity is
// an impulsive start.
#pragma once

#include <vector>

#include "indicial/aero_model.h"
#include "indicial/structure.h"

namespace indicial {

struct PrescribedMotion {
  double time_step = 0.0;                  // [s]
  std::vector<std::vector<double>> h;      // [blade][sample] [m]
  std::vector<std::vector<double>> alpha;  // [blade][sample] [rad]
};

struct BladeForces {
  std::vector<double> lift;    // [N/m], added mass included
  std::vector<double> moment;  // about the elastic axis [N]
};

struct PrescribedMotionForces {
  std::vector<double> t;  // [s]
  std::vector<BladeForces> blades;
};

// Throws std::invalid_argument for inconsistent sizes or a non-positive time step.
PrescribedMotionForces prescribed_motion_forces(const RotorAeroModel& model,
                                                const FlowConditions& flow,
                                                const PrescribedMotion& motion,
                                                bool coupling = true);

}  // namespace indicial
