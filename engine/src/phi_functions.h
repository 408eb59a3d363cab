// The phi functions of exponential integrators, at z = -x with x = mu tau >= 0 (a decaying
// mode mu over a step tau):
//   phi_0(z) = exp(z),  phi_{k+1}(z) = (phi_k(z) - 1/k!) / z,
// i.e. phi_k(-x) = int_0^1 exp(-x (1 - theta)) theta^(k-1) / (k-1)! dtheta. They give the
// exact integral of an exponential kernel against a polynomial input:
//   int_0^tau exp(-mu (tau - sigma)) sigma^k dsigma = k! tau^(k+1) phi_{k+1}(-mu tau).
#pragma once

#include <array>
#include <complex>

namespace indicial::detail {

// phi_0 .. phi_4 at -x, x >= 0, to round-off (Taylor series for x < 1, the recursion above).
std::array<double, 5> phi_functions(double x);

// The same at complex x = nu tau with Re x > 0 (a damped oscillation; Taylor series for |x| < 1).
std::array<std::complex<double>, 5> phi_functions(std::complex<double> x);

}  // namespace indicial::detail
