// The isolated-aerofoil limit in compressible flow: the cascade solver at zero stagger, IBPA pi
// and wide pitch against Possio's integral equation solved independently (possio_reference.h),
// itself checked against Theodorsen (M -> 0) and Prandtl-Glauert (k -> 0).
#include <catch2/catch.hpp>
#include <cmath>

#include "compressible_solver.h"
#include "possio_reference.h"
#include "theodorsen.h"

using indicial::Cascade;
using indicial::kPi;
using indicial::UnsteadyCoefficients;
using indicial::testing::PossioAerofoil;
using indicial::testing::relative_difference;

namespace {

constexpr double kElasticAxis = 0.3;

// The cascade of pitch s whose k lies midway between two cut-on frequencies: at zero stagger
// and IBPA pi mode r is cut on above k = beta pi (2 r + 1)/(M s), so q = M k s/(beta pi) is an
// even number. (At an odd q a mode is at cut-on and the blades resonate.)
UnsteadyCoefficients wide_cascade(double mach, double k, double q) {
  const double beta = std::sqrt(1.0 - mach * mach);
  Cascade cascade;
  cascade.stagger = 0.0;
  cascade.pitch_chord_ratio = q * beta * kPi / (mach * k);
  cascade.elastic_axis = kElasticAxis;
  cascade.mach = mach;
  return indicial::CompressibleSolver(cascade, kPi, 12).at(k);
}

// 2 x - y: the limit of a sequence whose deviation falls like s^-1/2, from s and 4 s.
UnsteadyCoefficients extrapolated(const UnsteadyCoefficients& x, const UnsteadyCoefficients& y) {
  return {2.0 * x.lift_h - y.lift_h, 2.0 * x.lift_alpha - y.lift_alpha,
          2.0 * x.moment_h - y.moment_h, 2.0 * x.moment_alpha - y.moment_alpha};
}

}  // namespace

TEST_CASE("the Possio reference tends to Theodorsen as M -> 0", "[compressible][possio]") {
  // Compressibility changes the coefficients by O(M^2).
  for (double k : {0.2, 1.0}) {
    const UnsteadyCoefficients theodorsen =
        indicial::testing::theodorsen_coefficients(k, kElasticAxis);
    const double coarse =
        relative_difference(PossioAerofoil(1e-2, k, 8).coefficients(kElasticAxis), theodorsen);
    const double fine =
        relative_difference(PossioAerofoil(1e-3, k, 8).coefficients(kElasticAxis), theodorsen);
    INFO("k " << k << ": M = 0.01 " << coarse << ", M = 0.001 " << fine);
    CHECK(fine < 3e-6);
    CHECK(coarse / fine > 30.0);
  }
}

TEST_CASE("the Possio reference has the Prandtl-Glauert lift slope as k -> 0",
          "[compressible][possio]") {
  // C_La -> -pi/beta (the lift slope 2 pi/beta per radian, L = rho U^2 c C_La alpha); the
  // unsteady correction is O(k ln k).
  for (double mach : {0.3, 0.7}) {
    const double slope = -kPi / std::sqrt(1.0 - mach * mach);
    auto deviation = [&](double k) {
      return std::abs(PossioAerofoil(mach, k, 8).coefficients(0.0).lift_alpha / slope - 1.0);
    };
    INFO("M " << mach);
    CHECK(deviation(1e-3) < 1e-2);
    CHECK(deviation(1e-2) > 5.0 * deviation(1e-3));
  }
}

TEST_CASE("the Possio reference converges with the collocation terms", "[compressible][possio]") {
  const UnsteadyCoefficients n4 = PossioAerofoil(0.7, 1.0, 4).coefficients(kElasticAxis);
  const UnsteadyCoefficients n6 = PossioAerofoil(0.7, 1.0, 6).coefficients(kElasticAxis);
  const UnsteadyCoefficients n12 = PossioAerofoil(0.7, 1.0, 12).coefficients(kElasticAxis);
  CHECK(relative_difference(n6, n12) < relative_difference(n4, n12));
  CHECK(relative_difference(n6, n12) < 1e-5);
}

TEST_CASE("a wide cascade at IBPA pi tends to the Possio aerofoil like (s/c)^-1/2",
          "[compressible][possio]") {
  // The neighbours' propagating waves fall like (distance)^-1/2 and, with k midway between
  // cut-on frequencies, add with alternating signs: the deviation is A s^-1/2 + O(1/s).
  for (double mach : {0.3, 0.5, 0.7}) {
    for (double k : {0.2, 0.5, 1.0}) {
      const UnsteadyCoefficients aerofoil = PossioAerofoil(mach, k, 12).coefficients(kElasticAxis);
      const UnsteadyCoefficients near = wide_cascade(mach, k, 4.0);
      const UnsteadyCoefficients far = wide_cascade(mach, k, 16.0);  // 4 times the pitch
      const double near_error = relative_difference(near, aerofoil);
      const double far_error = relative_difference(far, aerofoil);
      const double limit_error = relative_difference(extrapolated(far, near), aerofoil);
      INFO("M " << mach << " k " << k << ": " << near_error << " " << far_error << " "
                << limit_error);
      CHECK(near_error / far_error == Approx(2.0).margin(0.2));
      CHECK(far_error < 0.08);
      CHECK(limit_error < 0.15 * far_error);
      CHECK(limit_error < 1e-2);
    }
  }
}
