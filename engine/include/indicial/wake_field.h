// The downwash of the other blades' shed wakes near the cascade, and of every wake far downstream.
//
// With W(x) = int_1^inf exp(-j k (xi - 1)) K(x - xi) dxi (see own_wake.h), this part is
//   int_1^{1+L} exp(-j k (xi - 1)) K_others(x - xi) dxi      (Gauss-Legendre; smooth)
// + int_{1+L}^inf exp(-j k (xi - 1)) K(x - xi) dxi           (exactly, from K's far field),
// the far field being a sum of exponentials c exp(j q w), each integrated in closed form; at
// beta = 0 its constant term does not decay, and its Abel-limit integral is finite.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <vector>

#include "indicial/cascade_kernel.h"

namespace indicial {

class WakeField {
 public:
  using Complex = std::complex<double>;

  // field_points: chordwise positions x in (0, 1); near_length: L in chords;
  // max_reduced_frequency: the largest |k| asked for.
  WakeField(const CascadeKernel& kernel, std::vector<double> field_points, double near_length,
            double max_reduced_frequency);

  // j k times the integrals above at every field point.
  Eigen::VectorXcd downwash(Complex k) const;

 private:
  std::vector<double> field_points_;
  double near_length_;
  std::vector<CascadeKernel::FarFieldTerm> far_field_;
  Eigen::VectorXd near_nodes_;    // xi - 1 of the quadrature nodes
  Eigen::MatrixXcd near_kernel_;  // weight * K_others(x_a - xi_q)
  Eigen::MatrixXcd far_shape_;    // exp(j q (x_a - 1 - L)) per field point and far-field term
};

}  // namespace indicial
