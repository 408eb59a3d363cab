// Exact integration of one exponential lag term over an interval of length tau with the input
// linear between its end values u0 and u1 (SPEC section 6, direct convolution):
//   int_0^tau exp(-mu (tau - sigma)) u(sigma) dsigma = start * u0 + end * u1,
// and decay = exp(-mu tau) carries what came before the interval.
#pragma once

namespace indicial::detail {

struct ExponentialWeights {
  double decay = 1.0;
  double start = 0.0;
  double end = 0.0;
};

ExponentialWeights exponential_weights(double decay_rate, double tau);

}  // namespace indicial::detail
