// Damped-harmonic rational fits: functions that are known complex-pole rational functions are
// recovered (poles and values), real phases give conjugate pairs, and the damping floor holds.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <vector>

#include "indicial/rational_fit.h"

namespace {

using indicial::CoefficientForm;
using indicial::Complex;
using indicial::RationalFit;
using indicial::RationalFitOptions;

const Complex kJ(0.0, 1.0);

std::vector<double> frequencies(int n = 101, double k_max = 10.0) {
  std::vector<double> k(n);
  for (int i = 0; i < n; ++i) k[i] = -k_max + 2.0 * k_max * i / (n - 1);
  return k;
}

// A pitching-form function with complex decay rates nu and coefficients b, written out.
Complex pitching(const std::vector<Complex>& nu, const std::vector<Complex>& b, double k) {
  const Complex p = kJ * k;
  Complex value = Complex(0.4, 0.1) + Complex(-0.3, 0.2) * p + Complex(0.05, 0.0) * p * p;
  for (std::size_t j = 0; j < nu.size(); ++j) value += b[j] * p * p / (p + nu[j]);
  return value;
}

// The fitted rate nearest `rate`.
Complex nearest(const RationalFit& fit, Complex rate) {
  return *std::min_element(fit.nu.begin(), fit.nu.end(), [&](Complex l, Complex r) {
    return std::abs(l - rate) < std::abs(r - rate);
  });
}

}  // namespace

TEST_CASE("A damped-harmonic fit recovers the complex poles of a complex-pole function",
          "[damped_fit]") {
  const std::vector<Complex> nu{{0.4, 3.0}, {0.8, -6.5}};  // one-sided: a traveling wave
  const std::vector<Complex> b{{0.2, -0.1}, {-0.15, 0.05}};
  const std::vector<double> k = frequencies();
  std::vector<Complex> values;
  for (double kn : k) values.push_back(pitching(nu, b, kn));
  RationalFitOptions options;
  options.damped_harmonic = true;
  options.damped_tolerance = 1e-9;
  options.max_damped_poles = 2;
  const RationalFit fit = indicial::fit_rational(CoefficientForm::pitching, k, values, options);
  REQUIRE(fit.damped_terms() == 2);
  CHECK(fit.poles() == 0);
  for (const Complex& rate : nu) CHECK(std::abs(nearest(fit, rate) - rate) < 1e-8);
  CHECK(fit.max_error < 1e-9);
  CHECK(fit.meets_tolerance);
  for (double kn : {-7.3, 0.11, 4.4}) {
    CHECK(std::abs(fit(kn) - pitching(nu, b, kn)) < 1e-8);
  }
}

TEST_CASE(
    "At a real phase the damped-harmonic terms are conjugate pairs with conjugate "
    "coefficients",
    "[damped_fit]") {
  const Complex rate(0.5, 2.5);
  const Complex b(0.3, -0.2);
  const std::vector<double> k = frequencies();
  std::vector<Complex> values;
  for (double kn : k) {
    const Complex p = kJ * kn;
    values.push_back(1.0 + 0.5 * p + b * p / (p + rate) + std::conj(b) * p / (p + std::conj(rate)) +
                     0.7 * p / (p + 1.5));
  }
  RationalFitOptions options;
  options.damped_harmonic = true;
  options.real_coefficients = true;
  options.damped_tolerance = 1e-9;
  options.max_damped_poles = 4;
  const RationalFit fit = indicial::fit_rational(CoefficientForm::bending, k, values, options);
  CHECK(fit.max_error < 1e-9);
  REQUIRE(fit.damped_terms() % 2 == 0);
  const int fixed = 1 + fit.poles() + 1;
  for (int j = 0; j < fit.damped_terms(); j += 2) {
    CHECK(fit.nu[j + 1] == std::conj(fit.nu[j]));
    CHECK(fit.a[fixed + j + 1] == std::conj(fit.a[fixed + j]));
  }
  CHECK(std::abs(nearest(fit, rate) - rate) < 1e-7);
  for (double kn : {-3.3, 0.7, 9.1}) CHECK(std::abs(fit(-kn) - std::conj(fit(kn))) < 1e-12);
}

TEST_CASE("Damped-harmonic fits keep every complex rate above the damping floor", "[damped_fit]") {
  // A lightly damped resonance (damping ratio 0.01) fitted with a floor of 0.05.
  const std::vector<Complex> nu{{0.04, 4.0}};
  const std::vector<Complex> b{{0.05, 0.0}};
  const std::vector<double> k = frequencies();
  std::vector<Complex> values;
  for (double kn : k) values.push_back(pitching(nu, b, kn));
  RationalFitOptions options;
  options.damped_harmonic = true;
  options.max_damped_poles = 6;
  const RationalFit fit = indicial::fit_rational(CoefficientForm::pitching, k, values, options);
  for (const Complex& rate : fit.nu) {
    CHECK(rate.real() >= options.min_damping_ratio * std::abs(rate) * (1.0 - 1e-12));
  }
  for (double mu : fit.mu) CHECK(mu > 0.0);
  CHECK(std::isfinite(fit.max_error));
}
