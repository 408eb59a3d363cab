// The quasi-steady limit against an independent steady solution: a vortex lattice of the same
// cascade with the periodic (vector-mean frame) kernel, referred to the upstream flow angle.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>

#include "indicial/coefficients.h"

using indicial::Cascade;
using indicial::kPi;
using Complex = std::complex<double>;

namespace {

// Lift per unit normal velocity of the upstream flow, by N lumped vortices at the quarter points
// of N panels with collocation at the three-quarter points. A row of equal vortices induces, per
// unit circulation, Re[(1/2 d) cot(pi w / d)] upwards at distance w ahead along the chord line
// (d = s (sin xi + i cos xi)), zero on average; the upstream flow differs from the vector mean
// by Gamma cos(xi) / (2 s) normal to the chord.
double steady_lift_slope(const Cascade& cascade, int panels) {
  const Complex d = cascade.pitch_chord_ratio *
                    Complex(std::sin(cascade.stagger), std::cos(cascade.stagger));
  Eigen::MatrixXd influence(panels, panels);
  for (int i = 0; i < panels; ++i) {
    const double x = (i + 0.75) / panels;
    for (int j = 0; j < panels; ++j) {
      const double xi = (j + 0.25) / panels;
      const Complex z = kPi * (x - xi) / d;
      influence(i, j) = -std::real(std::cos(z) / std::sin(z) / (2.0 * d));
    }
  }
  influence.array() -= std::cos(cascade.stagger) / (2.0 * cascade.pitch_chord_ratio);
  const Eigen::VectorXd circulation =
      influence.partialPivLu().solve(Eigen::VectorXd::Ones(panels));
  return circulation.sum();
}

}  // namespace

TEST_CASE("the k -> 0 limit at zero phase angle is the steady lift per upstream angle",
          "[coefficients]") {
  for (const Cascade& cascade : {Cascade{0.5236, 1.0, 0.5}, Cascade{0.0, 0.7, 0.5},
                                 Cascade{-0.9, 2.0, 0.5}}) {
    const double coarse = steady_lift_slope(cascade, 400);
    const double fine = steady_lift_slope(cascade, 800);
    const double extrapolated = (4.0 * fine - coarse) / 3.0;  // second-order lattice
    const auto engine = indicial::cascade_coefficients(cascade, 0.0, 0.0, 0);
    INFO("stagger " << cascade.stagger << " s/c " << cascade.pitch_chord_ratio);
    CHECK(engine.lift_h.real() == Approx(extrapolated).epsilon(1e-6));
  }
}
