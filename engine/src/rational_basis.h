// The basis functions of the rational coefficient forms of theory.md (3.1), (3.2) in the Laplace
// variable p = jk, and the least-squares matrices built from them.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "indicial/rational_fit.h"

namespace indicial::detail {

inline constexpr int kMaxPoles = kMaxRationalPoles;

// Polynomial (quasi-steady and added-mass) terms: 1, p for bending; 1, p, p^2 for pitching.
inline int polynomial_terms(CoefficientForm form) {
  return form == CoefficientForm::bending ? 2 : 3;
}

// The polynomial term p^power.
inline Complex polynomial_term(Complex p, int power) {
  return power == 0 ? Complex(1.0) : (power == 1 ? p : p * p);
}

// Lag term: p/(p + mu) for bending, p^2/(p + mu) for pitching (mu real or complex).
template <typename Rate>
inline Complex lag_term(CoefficientForm form, Complex p, Rate mu) {
  const Complex numerator = form == CoefficientForm::bending ? p : p * p;
  const Complex denominator = p + mu;
  return numerator * std::conj(denominator) / std::norm(denominator);
}

// d/dmu of the lag term: -p/(p + mu)^2 for bending, -p^2/(p + mu)^2 for pitching.
inline Complex lag_term_rate_derivative(CoefficientForm form, Complex p, double mu) {
  const Complex denominator = p + mu;
  return -lag_term(form, p, mu) * std::conj(denominator) / std::norm(denominator);
}

// The complex least-squares matrix at the samples p, columns ordered as the coefficients a:
// 1, the lag terms of mu_1..mu_I, then p (and p^2), then the lag terms of nu_1..nu_J.
inline Eigen::MatrixXcd design_matrix(CoefficientForm form, const Eigen::VectorXcd& p,
                                      const std::vector<double>& mu,
                                      const std::vector<Complex>& nu = {}) {
  const int poles = static_cast<int>(mu.size());
  const int fixed = 1 + poles + polynomial_terms(form) - 1;
  Eigen::MatrixXcd matrix(p.size(), fixed + static_cast<int>(nu.size()));
  for (Eigen::Index n = 0; n < p.size(); ++n) {
    matrix(n, 0) = 1.0;
    for (int i = 0; i < poles; ++i) matrix(n, 1 + i) = lag_term(form, p(n), mu[i]);
    for (int power = 1; power < polynomial_terms(form); ++power) {
      matrix(n, poles + power) = polynomial_term(p(n), power);
    }
    for (std::size_t j = 0; j < nu.size(); ++j) matrix(n, fixed + j) = lag_term(form, p(n), nu[j]);
  }
  return matrix;
}

// The real problem equivalent to a complex one with real unknowns: real parts stacked on
// imaginary parts.
template <typename ComplexBlock, typename RealBlock>
inline void stack_real_imag(const ComplexBlock& complex_rows, RealBlock&& real_rows) {
  const Eigen::Index rows = complex_rows.rows();
  real_rows.topRows(rows) = complex_rows.real();
  real_rows.bottomRows(rows) = complex_rows.imag();
}

}  // namespace indicial::detail
