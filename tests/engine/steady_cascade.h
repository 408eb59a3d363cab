// An independent steady solution of a flat-plate cascade for tests: a vortex lattice of the same
// cascade with the periodic (vector-mean frame) kernel, referred to the upstream flow angle.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "indicial/cascade.h"

namespace indicial::testing {

// Lift per unit normal velocity of the upstream flow, by N lumped vortices at the quarter points
// of N panels with collocation at the three-quarter points. A row of equal vortices induces, per
// unit circulation, Re[(1/2 d) cot(pi w / d)] upwards at distance w ahead along the chord line
// (d = s (sin xi + i cos xi)), zero on average; the upstream flow differs from the vector mean
// by Gamma cos(xi) / (2 s) normal to the chord.
inline double steady_lift_slope(const Cascade& cascade, int panels) {
  const std::complex<double> d =
      cascade.pitch_chord_ratio *
      std::complex<double>(std::sin(cascade.stagger), std::cos(cascade.stagger));
  Eigen::MatrixXd influence(panels, panels);
  for (int i = 0; i < panels; ++i) {
    const double x = (i + 0.75) / panels;
    for (int j = 0; j < panels; ++j) {
      const double xi = (j + 0.25) / panels;
      const std::complex<double> z = indicial::kPi * (x - xi) / d;
      influence(i, j) = -std::real(std::cos(z) / std::sin(z) / (2.0 * d));
    }
  }
  influence.array() -= std::cos(cascade.stagger) / (2.0 * cascade.pitch_chord_ratio);
  const Eigen::VectorXd circulation = influence.partialPivLu().solve(Eigen::VectorXd::Ones(panels));
  return circulation.sum();
}

}  // namespace indicial::testing
