// Decay time constants of a blade's response (SPEC section 8).
#pragma once

#include <optional>
#include <vector>

#include "indicial/rational_fit.h"
#include "indicial/structure.h"

namespace indicial {

// From the last two positive peaks (local maxima, refined by a parabola through the three
// samples around each) of a uniformly or non-uniformly sampled record x(t):
//   tau = (t2 - t1) / ln(x1 / x2).
// Empty with fewer than two positive peaks or when the peaks do not decrease.
std::optional<double> decay_time_from_peaks(const std::vector<double>& t,
                                            const std::vector<double>& x);

// First-order estimates from a coefficient read at the in-air frequency:
//   tau_h = -2 m / (rho U c Re C_Lh)                          [s]
std::optional<double> bending_decay_time(Complex lift_h, double mass, const FlowConditions& flow);
//   tau_a = -2 I omega / (rho U^2 c^2 Im C_Ma), I about the elastic axis, omega [rad/s]
std::optional<double> torsion_decay_time(Complex moment_alpha, double inertia_elastic_axis,
                                         double omega, const FlowConditions& flow);

}  // namespace indicial
