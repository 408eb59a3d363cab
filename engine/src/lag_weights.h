// Exact integration of exponential lag terms over an interval of length tau with the input
// linear between its end values u0 and u1 (SPEC section 6, direct convolution):
//   int_0^tau exp(-mu (tau - sigma)) u(sigma) dsigma = start * u0 + end * u1,
// and decay = exp(-mu tau) carries what came before the interval. Element-wise over mu.
#pragma once

#include <Eigen/Dense>

namespace indicial::detail {

struct ExponentialWeightArrays {
  Eigen::ArrayXd decay, start, end;
};

ExponentialWeightArrays exponential_weights(const Eigen::ArrayXd& decay_rate, double tau);

}  // namespace indicial::detail
