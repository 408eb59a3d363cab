// Rational approximation of an unsteady coefficient in the reduced frequency k (theory.md (3.1),
// (3.2)):
//   bending:  C(k) = a0 + sum_i a_i (jk)/(jk + mu_i) + a_{I+1} (jk)
//   pitching: C(k) = a0 + sum_i a_i (jk)^2/(jk + mu_i) + a_{I+1} (jk) + a_{I+2} (jk)^2
// with real decay rates mu_i > 0 (units U/c) and complex a.
//
// Damped-harmonic fits (theory.md section 11.8) add lag terms with complex decay rates nu_j,
// Re nu_j >= zeta_min |nu_j| (each a damped oscillation exp(-nu_j s) in the time domain):
//   bending: + sum_j b_j (jk)/(jk + nu_j),   pitching: + sum_j b_j (jk)^2/(jk + nu_j),
// their coefficients b_j stored after the polynomial ones in a. At real phases (real a) the
// nu_j come in adjacent conjugate pairs with conjugate b_j, so the function is real in time.
//
// Given the mu's the coefficients a follow from a linear least-squares problem; the mu's are
// optimised jointly by variable projection (Levenberg-Marquardt on the projected residual in
// theta = ln mu) from a log-spaced grid of starts and deterministic pseudo-random starts.
#pragma once

#include <complex>
#include <cstdint>
#include <vector>

namespace indicial {

using Complex = std::complex<double>;

enum class CoefficientForm { bending, pitching };

inline constexpr int kMaxRationalPoles = 4;  // the most lag terms a fit may have

struct RationalFitOptions {
  int poles = 2;            // number of lag terms I, 1..4; 0 asks for the fewest meeting tolerance
  double tolerance = 1e-3;  // target max error relative to max|C| (used by poles = 0)
  bool real_coefficients = false;  // force real a (IBPA 0 and pi)
  double min_pole_ratio = 1.05;    // neighbouring mu's differ at least by this factor

  // The pole search. Starting decay rates lie in [1e-3, 2] * max|k| ([0.01, 20] for the
  // usual k_max = 10); the optimised ones are kept in [1e-3, 10] * max|k| ([0.01, 100]).
  int grid_points = 8;        // log-spaced decay rates; every ascending I-subset is a start
  int random_starts = 24;     // further starts, log-uniform pseudo-random decay rates
  std::uint64_t seed = 1972;  // seed of the pseudo-random starts (fits are deterministic)
  int refined_starts = 6;     // the best (and mutually distinct) starts refined by LM
  int max_iterations = 60;    // Levenberg-Marquardt iterations per refined start

  // Damped-harmonic fit (replaces the real-lag search above when set): poles real or complex,
  // located by vector fitting, their number raised two at a time until max_error <=
  // damped_tolerance or max_damped_poles is reached.
  bool damped_harmonic = false;
  double damped_tolerance = 0.02;   // target max error relative to max|C|
  int max_damped_poles = 48;        // the most poles (real and complex) of such a fit
  double min_damping_ratio = 0.05;  // Re nu >= this * |nu|: every complex term decays
  int relocations = 20;             // vector-fitting pole relocations per order
};

struct RationalFit {
  CoefficientForm form = CoefficientForm::bending;
  std::vector<double> mu;   // decay rates mu_1..mu_I [U/c], ascending
  std::vector<Complex> a;   // a0, a_1..a_I, the jk term (and the (jk)^2 term for pitching), b_j
  std::vector<Complex> nu;  // complex decay rates [U/c] of the damped-harmonic terms
  double rms_error = 0.0;   // RMS error over the samples relative to max|C|
  double max_error = 0.0;   // max error over the samples relative to max|C|
  // 2-norm condition number of the least-squares matrix at the optimum, its columns scaled to
  // unit norm (the matrix the solver factorises; the real stacked one for real coefficients).
  double condition_number = 0.0;
  bool meets_tolerance = true;  // max_error <= tolerance

  int poles() const { return static_cast<int>(mu.size()); }
  int damped_terms() const { return static_cast<int>(nu.size()); }
  // The rational function at reduced frequency k (complex k allowed: jk is the Laplace variable).
  Complex operator()(Complex k) const;
};

// Least-squares fit of `values` sampled at reduced frequencies `k` (both signs present).
// Throws std::invalid_argument for invalid options or samples (sizes, non-finite numbers).
// Relative errors are taken against max|C| over the samples (against 1 if all values vanish).
RationalFit fit_rational(CoefficientForm form, const std::vector<double>& k,
                         const std::vector<Complex>& values, const RationalFitOptions& options);

// The fit of the mirrored phase angle 2*pi - beta: same mu, conjugate a and nu.
// conjugate(fit)(k) == conj(fit(-k)) for real k.
RationalFit conjugate(const RationalFit& fit);

}  // namespace indicial
