// Galerkin projections of the logarithmic kernels of unsteady compressible flow, in closed form.
//
// With x = (1 - cos theta)/2, xi = (1 - cos phi)/2 and the Glauert basis
// B_0 = 1 + cos phi, B_n = sin(n phi) sin(phi) (so that dp dxi = sum_n a_n B_n d phi),
//   G(m, n) = int_0^pi cos(m theta) int_0^pi F(x - xi) B_n(phi) d phi d theta
// for F = ln|x - xi| and F = (x - xi) ln|x - xi|, from
//   int_0^pi ln|cos phi - cos theta| cos(j phi) d phi = -pi ln 2 (j = 0), -(pi/j) cos(j theta).
#pragma once

#include <Eigen/Dense>

namespace indicial {

// F = ln|x - xi|, m, n < terms.
Eigen::MatrixXd log_kernel_projection(int terms);

// F = (x - xi) ln|x - xi|, m, n < terms.
Eigen::MatrixXd x_log_kernel_projection(int terms);

}  // namespace indicial
