// The indicial function of one fitted coefficient (theory.md (3.7), (3.8)): the aerodynamic
// response to an impulsive acceleration, in engine time s = t U / c.
//   bending:  M(s) = a0 H(s) + sum_i a_i exp(-mu_i s) + a_{I+1} delta(s)
//   pitching: M(s) = a0 r(s) + sum_i a_i exp(-mu_i s) + a_{I+1} H(s) + a_{I+2} delta(s)
// with H the unit step, r the ramp and delta the impulse; a damped-harmonic term
// b_j p/(p + nu_j) (or p^2/(p + nu_j)) adds the damped oscillation b_j exp(-nu_j s). Quasi-steady
// terms (ramp, step), shed-wake lag terms (the exponentials) and added mass (the impulse).
#pragma once

#include <vector>

#include "indicial/rational_fit.h"

namespace indicial {

struct IndicialFunction {
  Complex ramp;                           // coefficient of r(s)
  Complex step;                           // coefficient of H(s)
  Complex impulse;                        // coefficient of delta(s)
  std::vector<double> decay_rate;         // mu_i [U/c]
  std::vector<Complex> lag_amplitude;     // a_i
  std::vector<Complex> damped_rate;       // nu_j [U/c] of the damped-harmonic terms
  std::vector<Complex> damped_amplitude;  // b_j

  // ramp s + step + sum_i a_i exp(-mu_i s) + sum_j b_j exp(-nu_j s), the part without the
  // impulse, for s >= 0.
  Complex smooth(double s) const;
};

// The inverse Laplace transform of C(p)/p (bending: C multiplies the velocity) or C(p)/p^2
// (pitching: C multiplies the displacement), p = jk: the response to an impulsive acceleration.
IndicialFunction indicial_function(const RationalFit& fit);

}  // namespace indicial
