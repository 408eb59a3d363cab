// Decay time constants of a blade's response (theory.md section 9).
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "indicial/rational_fit.h"
#include "indicial/structure.h"

namespace indicial {

// From the last two successive peaks of a record x(t), late in the record where the lag terms'
// start-up transient has gone: tau = (t2 - t1) / ln(x1 / x2). Every extremum is refined by the
// parabola through its three samples, and a peak's height x_i is measured from the mean of the
// troughs before and after it: the slowly decaying, non-oscillating response of the shed-wake
// lag states then cancels to second order, while for a pure damped sinusoid the ratio of
// successive heights is exactly exp(-(t2 - t1) / tau). Troughs count as downward peaks; of the
// two kinds, the pair that ends later in the record is used.
// Empty without two peaks between troughs or when the heights do not decrease.
std::optional<double> decay_time_from_peaks(const std::vector<double>& t,
                                            const std::vector<double>& x);

// First-order estimates from a coefficient read at the in-air frequency:
//   tau_h = -2 m / (rho U c Re C_Lh)                          [s]
std::optional<double> bending_decay_time(Complex lift_h, double mass, const FlowConditions& flow);
//   tau_a = -2 I omega / (rho U^2 c^2 Im C_Ma), I about the elastic axis, omega [rad/s]
std::optional<double> torsion_decay_time(Complex moment_alpha, double inertia_elastic_axis,
                                         double omega, const FlowConditions& flow);

// The in-air frequency of a single-DOF blade at one interblade phase angle by p-k iteration: the
// flutter equation with the coefficient frozen at k = omega c / U,
//   bending: m p^2 - rho U c C_Lh(k) p + K_h = 0,   torsion: I p^2 + K_a - rho U^2 c^2 C_Ma(k) = 0,
// gives the root p of positive frequency; omega <- Im p from the in-vacuum frequency until it no
// longer changes (relative 1e-12). The decay time is then the first-order formula above at that
// frequency. `coefficient(k)` is C_Lh (bending) or C_Ma (torsion) at real k >= 0.
struct InAirDecay {
  std::optional<double> decay_time;  // [s]; empty when it does not decay or did not converge
  double omega = 0.0;                // in-air frequency [rad/s]
  int iterations = 0;                // coefficient evaluations
  bool converged = false;
};
enum class SingleDof { bending, torsion };
InAirDecay in_air_decay_time(SingleDof dof, const std::function<Complex(double k)>& coefficient,
                             const BladeProperties& blade, const FlowConditions& flow);

// The same flutter equation solved at complex frequency from real-k coefficients alone: the
// root p of the decaying motion exp(p t) has the complex reduced frequency k + j g = -j p c / U,
// at which the coefficient is continued by its Taylor series about the real k,
//   C(k + j g) = C(k) + j g C'(k) - g^2 C''(k) / 2,
// the derivatives by central differences of `coefficient` with the given step in k (about
// max(k, step), so that no coefficient is read below k = 0). p is iterated until it changes by
// at most 1e-9 relatively (the round-off of the differences); the decay time is -1 / Re p, the
// frequency Im p. Where the first-order estimate reads the coefficient at a real frequency and so
// errs by some percent for strongly damped modes, this agrees with the eigenvalues to the
// continuation's third-order error. Throws std::invalid_argument for a step
// <= 0; `iterations` counts coefficient evaluations.
InAirDecay complex_frequency_decay_time(SingleDof dof,
                                        const std::function<Complex(double k)>& coefficient,
                                        const BladeProperties& blade, const FlowConditions& flow,
                                        double step = 1e-3);

}  // namespace indicial
