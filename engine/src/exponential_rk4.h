// Exponential fourth-order Runge-Kutta (ETDRK4, Cox & Matthews 2002) for the lag states of the
// march, y' = -mu y + u(s): the decay -mu y is integrated exactly and only the input u (a
// blade state) by the Runge-Kutta stages, so that no decay rate limits the step. Over a step
// tau, with N_1..N_4 the inputs at the four stages:
//   a = E2 y + Q N_1,   b = E2 y + Q N_2,   c = E2 a + Q (2 N_3 - N_1),
//   y_new = E y + f1 N_1 + 2 f2 (N_2 + N_3) + f3 N_4,
// E = exp(-mu tau), E2 = exp(-mu tau / 2), Q = (tau / 2) phi_1(-mu tau / 2),
// f1 = tau (phi_1 - 3 phi_2 + 4 phi_3), f2 = tau (phi_2 - 2 phi_3), f3 = tau (4 phi_3 - phi_2).
// At mu = 0 these are the classical RK4 weights (E = 1, Q = tau / 2, f = tau / 6). A complex
// decay rate nu (a damped-harmonic lag, y' = -nu y + u) is integrated exactly the same way with
// the phi functions at complex argument; real rates keep the real evaluation.
#pragma once

#include <Eigen/Dense>

namespace indicial::detail {

struct ExponentialRk4Weights {
  Eigen::ArrayXcd e, e2, q, f1, f2, f3;  // element-wise over the decay rates
};

ExponentialRk4Weights exponential_rk4_weights(const Eigen::ArrayXcd& decay_rate, double tau);

}  // namespace indicial::detail
