// Theodorsen's isolated-airfoil coefficients, written independently of the engine for tests.
#pragma once

#include <cmath>
#include <complex>

#include "indicial/coefficients.h"

namespace indicial::testing {

// C(kb) = H1(kb) / (H1(kb) + j H0(kb)), Hankel functions of the second kind, kb on the semichord.
inline std::complex<double> theodorsen_function(double kb) {
  if (kb == 0.0) return 1.0;  // the steady limit
  const std::complex<double> h1(std::cyl_bessel_j(1.0, kb), -std::cyl_neumann(1.0, kb));
  const std::complex<double> h0(std::cyl_bessel_j(0.0, kb), -std::cyl_neumann(0.0, kb));
  return h1 / (h1 + std::complex<double>(0.0, 1.0) * h0);
}

// Sears' gust lift for the full-chord k with the phase referred to the leading edge:
// C_Lw = pi S(k/2) exp(-j k/2), S = C (J0 - j J1) + j J1 with Theodorsen's C.
inline std::complex<double> sears_gust_lift(double k) {
  const std::complex<double> j(0.0, 1.0);
  const double sigma = 0.5 * k;
  const double bessel0 = std::cyl_bessel_j(0.0, sigma);
  const double bessel1 = std::cyl_bessel_j(1.0, sigma);
  const std::complex<double> sears =
      theodorsen_function(sigma) * (bessel0 - j * bessel1) + j * bessel1;
  return 3.14159265358979323846 * sears * std::exp(-j * sigma);
}

// Theodorsen's lift and moment (h down, alpha nose up, semichord b = 1/2, pivot a semichords aft
// of mid-chord) rewritten for h up, alpha nose down and the full-chord k of the engine.
inline UnsteadyCoefficients theodorsen_coefficients(double k, double elastic_axis) {
  const std::complex<double> j(0.0, 1.0);
  const double pi = 3.14159265358979323846;
  const double b = 0.5;
  const double a = 2.0 * elastic_axis - 1.0;
  const std::complex<double> c = theodorsen_function(k * b);
  UnsteadyCoefficients t;
  t.lift_h = -pi * b * b * j * k - 2.0 * pi * b * c;
  t.lift_alpha =
      -pi * b * b * (j * k + b * a * k * k) - 2.0 * pi * b * c * (1.0 + j * b * (0.5 - a) * k);
  t.moment_h = pi * b * b * b * a * j * k + 2.0 * pi * b * b * (a + 0.5) * c;
  t.moment_alpha = -pi * b * b * (b * (0.5 - a) * j * k - b * b * (0.125 + a * a) * k * k) +
                   2.0 * pi * b * b * (a + 0.5) * c * (1.0 + j * b * (0.5 - a) * k);
  return t;
}

// max over the four coefficients of |x - y| / max|y|.
inline double relative_difference(const UnsteadyCoefficients& x, const UnsteadyCoefficients& y) {
  const double scale = std::max(std::max(std::abs(y.lift_h), std::abs(y.lift_alpha)),
                                std::max(std::abs(y.moment_h), std::abs(y.moment_alpha)));
  const double difference = std::max(
      std::max(std::abs(x.lift_h - y.lift_h), std::abs(x.lift_alpha - y.lift_alpha)),
      std::max(std::abs(x.moment_h - y.moment_h), std::abs(x.moment_alpha - y.moment_alpha)));
  return difference / scale;
}

}  // namespace indicial::testing
