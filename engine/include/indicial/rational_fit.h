// Rational approximation of an unsteady coefficient in the reduced frequency k (SPEC section 4):
//   bending:  C(k) = a0 + sum_i a_i (jk)/(jk + mu_i) + a_{I+1} (jk)
//   pitching: C(k) = a0 + sum_i a_i (jk)^2/(jk + mu_i) + a_{I+1} (jk) + a_{I+2} (jk)^2
// with real decay rates mu_i > 0 (units U/c) and complex a.
#pragma once

#include <complex>
#include <vector>

namespace indicial {

using Complex = std::complex<double>;

enum class CoefficientForm { bending, pitching };

struct RationalFitOptions {
  int poles = 2;               // number of lag terms I, 1..4; 0 asks for the fewest meeting tolerance
  double tolerance = 1e-3;     // target max error relative to max|C| (used by poles = 0)
  bool real_coefficients = false;  // force real a (IBPA 0 and pi)
  double min_pole_ratio = 1.05;    // neighbouring mu's differ at least by this factor
};

struct RationalFit {
  CoefficientForm form = CoefficientForm::bending;
  std::vector<double> mu;   // decay rates mu_1..mu_I [U/c], ascending
  std::vector<Complex> a;   // a0, a_1..a_I, then the jk term (and the (jk)^2 term for pitching)
  double rms_error = 0.0;   // RMS error over the samples relative to max|C|
  double max_error = 0.0;   // max error over the samples relative to max|C|
  double condition_number = 0.0;  // of the least-squares matrix at the optimum
  bool meets_tolerance = true;    // max_error <= tolerance

  int poles() const { return static_cast<int>(mu.size()); }
  // The rational function at reduced frequency k (complex k allowed: jk is the Laplace variable).
  Complex operator()(Complex k) const;
};

// Least-squares fit of `values` sampled at reduced frequencies `k` (both signs present).
RationalFit fit_rational(CoefficientForm form, const std::vector<double>& k,
                         const std::vector<Complex>& values, const RationalFitOptions& options);

// The fit of the mirrored phase angle 2*pi - beta: same mu, conjugate a.
RationalFit conjugate(const RationalFit& fit);

}  // namespace indicial
