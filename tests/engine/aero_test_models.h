// Hand-built aerodynamic models for the time-domain tests: an isolated airfoil (R.T. Jones'
// approximation of Theodorsen's function, elastic axis at mid-chord, the sign conventions of
// theory.md section 1) and IBPA-dependent synthetic fits, conjugate at beta and 2 pi - beta.
// Independent of the fitter.
#pragma once

#include <cmath>
#include <functional>
#include <vector>

#include "indicial/aero_model.h"
#include "indicial/cascade.h"
#include "indicial/structure.h"

namespace indicial::test {

inline constexpr Complex kJ{0.0, 1.0};
inline constexpr double kJonesB[] = {0.165, 0.335};
inline constexpr double kJonesMu[] = {0.0455 * 2, 0.3 * 2};  // full-chord k

// C(k) ~ 1 - 0.165 jk/(jk + 0.091) - 0.335 jk/(jk + 0.6), k on the full chord.
inline Complex jones_theodorsen(Complex k) {
  Complex c = 1.0;
  for (int i = 0; i < 2; ++i) c -= kJonesB[i] * kJ * k / (kJ * k + kJonesMu[i]);
  return c;
}

// Thin-airfoil coefficients at mid-chord with h up, alpha nose down, L up, M nose down.
inline Complex jones_lift_h(Complex k) { return -kPi * jones_theodorsen(k) - kJ * kPi * k / 4.0; }
inline Complex jones_moment_h(Complex k) { return kPi / 4.0 * jones_theodorsen(k); }
inline Complex jones_lift_alpha(Complex k) {
  return -kPi * jones_theodorsen(k) * (1.0 + kJ * k / 4.0) - kJ * kPi * k / 4.0;
}
inline Complex jones_moment_alpha(Complex k) {
  const Complex p = kJ * k;
  return kPi / 4.0 * jones_theodorsen(k) * (1.0 + p / 4.0) - kPi * p / 16.0 - kPi * p * p / 128.0;
}

inline RationalFit make_fit(CoefficientForm form, std::vector<double> mu, std::vector<Complex> a) {
  RationalFit fit;
  fit.form = form;
  fit.mu = std::move(mu);
  fit.a = std::move(a);
  return fit;
}

// The fits of the four Jones coefficients (exact rational functions, derived by hand with
// jk/(jk+mu) = jk/mu - (jk)^2/(mu (jk+mu)) and C (1 + jk/4) = 1 + jk (1/4 - sum b/mu)
// + sum b (1/mu - 1/4) (jk)^2/(jk + mu)).
inline IbpaModel jones_model(double ibpa) {
  const std::vector<double> mu(std::begin(kJonesMu), std::end(kJonesMu));
  double b_over_mu = 0.0;
  std::vector<Complex> pitch_lag;
  for (int i = 0; i < 2; ++i) {
    b_over_mu += kJonesB[i] / kJonesMu[i];
    pitch_lag.push_back(kJonesB[i] * (1.0 / kJonesMu[i] - 0.25));
  }
  IbpaModel model;
  model.ibpa = ibpa;
  model.lift_h = make_fit(CoefficientForm::bending, mu,
                          {-kPi, kPi * kJonesB[0], kPi * kJonesB[1], -kPi / 4.0});
  model.moment_h = make_fit(CoefficientForm::bending, mu,
                            {kPi / 4.0, -kPi / 4.0 * kJonesB[0], -kPi / 4.0 * kJonesB[1], 0.0});
  model.lift_alpha =
      make_fit(CoefficientForm::pitching, mu,
               {-kPi, -kPi * pitch_lag[0], -kPi * pitch_lag[1], -kPi / 2.0 + kPi * b_over_mu, 0.0});
  model.moment_alpha = make_fit(CoefficientForm::pitching, mu,
                                {kPi / 4.0, kPi / 4.0 * pitch_lag[0], kPi / 4.0 * pitch_lag[1],
                                 kPi / 4.0 * (0.25 - b_over_mu) - kPi / 16.0, -kPi / 128.0});
  return model;
}

// The rational functions (3.1), (3.2) of theory.md, written out independently of the library.
inline Complex evaluate(const RationalFit& fit, Complex k) {
  const Complex p = kJ * k;
  const int poles = fit.poles();
  const bool bending = fit.form == CoefficientForm::bending;
  Complex value = fit.a[0] + fit.a[poles + 1] * p;
  if (!bending) value += fit.a[poles + 2] * p * p;
  for (int i = 0; i < poles; ++i) {
    value += fit.a[i + 1] * (bending ? p : p * p) / (p + fit.mu[i]);
  }
  const int first_damped = poles + (bending ? 2 : 3);
  for (std::size_t j = 0; j < fit.nu.size(); ++j) {
    value += fit.a[first_damped + j] * (bending ? p : p * p) / (p + fit.nu[j]);
  }
  return value;
}

inline RationalFit mirrored(const RationalFit& fit) {
  RationalFit mirror = fit;
  for (Complex& a : mirror.a) a = std::conj(a);
  for (Complex& nu : mirror.nu) nu = std::conj(nu);
  return mirror;
}

// A rotor whose fits at l <= B/2 come from `at_ibpa(beta)` and at l > B/2 are their conjugates.
inline RotorAeroModel rotor_model(int blades, const std::function<IbpaModel(double)>& at_ibpa) {
  RotorAeroModel rotor;
  for (int l = 0; l < blades; ++l) {
    const double beta = 2.0 * kPi * l / blades;
    if (2 * l <= blades) {
      rotor.ibpas.push_back(at_ibpa(beta));
    } else {
      const IbpaModel& source = rotor.ibpas[blades - l];
      rotor.ibpas.push_back({beta, mirrored(source.lift_h), mirrored(source.lift_alpha),
                             mirrored(source.moment_h), mirrored(source.moment_alpha)});
    }
  }
  return rotor;
}

// The Jones fits perturbed with the phase angle: mu scaled by 1 + 0.2 cos(beta), a by
// 1 + 0.3 cos(beta) plus 0.2 j sin(beta) |a| (real at beta = 0 and pi).
inline IbpaModel synthetic_model(double beta) {
  IbpaModel model = jones_model(beta);
  for (RationalFit* fit :
       {&model.lift_h, &model.lift_alpha, &model.moment_h, &model.moment_alpha}) {
    for (double& mu : fit->mu) mu *= 1.0 + 0.2 * std::cos(beta);
    for (Complex& a : fit->a) {
      a = a * (1.0 + 0.3 * std::cos(beta)) + 0.2 * kJ * std::sin(beta) * std::abs(a);
    }
  }
  return model;
}

// synthetic_model with damped-harmonic terms (complex decay rates) in every fit: at real phases
// (beta = 0, pi) a conjugate pair with conjugate coefficients, elsewhere two one-sided terms.
inline IbpaModel resonant_model(double beta) {
  IbpaModel model = synthetic_model(beta);
  const bool real_phase = std::abs(std::sin(beta)) < 1e-12;
  for (RationalFit* fit :
       {&model.lift_h, &model.lift_alpha, &model.moment_h, &model.moment_alpha}) {
    const Complex nu(0.3 + 0.05 * std::cos(beta), 1.6 + 0.3 * std::cos(beta));
    const Complex b = 0.08 * std::abs(fit->a[0]) * Complex(1.0, 0.5 * std::sin(beta) + 0.3);
    fit->nu = {nu, real_phase ? std::conj(nu) : Complex(0.5, -2.8)};
    fit->a.push_back(b);
    fit->a.push_back(real_phase ? std::conj(b) : 0.5 * b);
  }
  return model;
}

inline IbpaModel still_air_model(double beta) {
  IbpaModel model;
  model.ibpa = beta;
  model.lift_h = model.moment_h = make_fit(CoefficientForm::bending, {}, {0.0, 0.0});
  model.lift_alpha = model.moment_alpha = make_fit(CoefficientForm::pitching, {}, {0.0, 0.0, 0.0});
  return model;
}

// The reference example (docs/results.md): in-vacuum bending and torsion frequencies both 107.6 Hz.
inline BladeProperties reference_blade() { return {0.8640, 0.000462, 0.0, 394600.0, 211.0}; }
inline FlowConditions reference_flow() { return {1.225, 75.0, 0.10}; }

// The reference blade with torsion and bending stiffness scattered by +-5% in a fixed pattern.
inline std::vector<BladeProperties> scattered_rotor(int blades) {
  std::vector<BladeProperties> rotor(blades, reference_blade());
  for (int n = 0; n < blades; ++n) {
    rotor[n].torsion_stiffness *= 1.0 + 0.05 * ((n * 37) % 11 - 5) / 5.0;
    rotor[n].bending_stiffness *= 1.0 + 0.05 * ((n * 53) % 7 - 3) / 3.0;
  }
  return rotor;
}

}  // namespace indicial::test
