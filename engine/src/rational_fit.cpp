#include "indicial/rational_fit.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "rational_basis.h"
#include "variable_projection.h"
#include "vector_fitting.h"

namespace indicial {
namespace {

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument("rational fit: " + message);
}

// The number of coefficients a of a fit with `poles` real and `damped` complex lag terms.
int coefficient_count(CoefficientForm form, int poles, int damped = 0) {
  return 1 + poles + detail::polynomial_terms(form) - 1 + damped;
}

void validate(CoefficientForm form, const std::vector<double>& k,
              const std::vector<Complex>& values, const RationalFitOptions& options) {
  require(options.poles >= 0 && options.poles <= detail::kMaxPoles,
          "poles must be 1.." + std::to_string(detail::kMaxPoles) + " or 0 (auto), got " +
              std::to_string(options.poles));
  require(std::isfinite(options.tolerance) && options.tolerance > 0.0,
          "tolerance must be finite and positive");
  require(std::isfinite(options.min_pole_ratio) && options.min_pole_ratio >= 1.0 &&
              options.min_pole_ratio <= 100.0,
          "min_pole_ratio must lie in [1, 100]");
  require(options.grid_points >= 0 && options.random_starts >= 0 &&
              options.grid_points + options.random_starts > 0,
          "grid_points and random_starts must be >= 0 and not both zero");
  require(options.refined_starts >= 1, "refined_starts must be >= 1");
  require(std::isfinite(options.damped_tolerance) && options.damped_tolerance > 0.0,
          "damped_tolerance must be finite and positive");
  require(options.max_damped_poles >= 2 && options.max_damped_poles <= 60,
          "max_damped_poles must lie in [2, 60]");
  require(options.min_damping_ratio >= 0.0 && options.min_damping_ratio < 1.0,
          "min_damping_ratio must lie in [0, 1)");
  require(options.relocations >= 1 && options.relocations <= 200,
          "relocations must lie in [1, 200]");
  require(options.max_iterations >= 1, "max_iterations must be >= 1");
  require(!k.empty(), "no samples");
  require(k.size() == values.size(), "k has " + std::to_string(k.size()) + " samples but values " +
                                         std::to_string(values.size()));
  double k_max = 0.0;
  for (std::size_t n = 0; n < k.size(); ++n) {
    require(std::isfinite(k[n]), "reduced frequency k[" + std::to_string(n) + "] is not finite");
    require(std::isfinite(values[n].real()) && std::isfinite(values[n].imag()),
            "value[" + std::to_string(n) + "] is not finite");
    k_max = std::max(k_max, std::abs(k[n]));
  }
  require(k_max > 0.0, "all reduced frequencies are zero");
  const int poles =
      options.damped_harmonic ? 2 : (options.poles == 0 ? detail::kMaxPoles : options.poles);
  const int unknowns = coefficient_count(form, poles);
  const std::size_t equations = options.real_coefficients ? 2 * k.size() : k.size();
  require(equations >= static_cast<std::size_t>(unknowns),
          std::to_string(k.size()) + " samples are too few for " + std::to_string(unknowns) +
              " coefficients");
}

// The errors of the fit with coefficients fit.a and design matrix `design`, relative to max|C|.
void measure_error(const Eigen::MatrixXcd& design, const Eigen::VectorXcd& values,
                   RationalFit& fit) {
  const Eigen::VectorXcd a = Eigen::Map<const Eigen::VectorXcd>(fit.a.data(), fit.a.size());
  const Eigen::VectorXd error = (design * a - values).cwiseAbs();
  const double largest = values.cwiseAbs().maxCoeff();
  const double reference = largest > 0.0 ? largest : 1.0;
  fit.max_error = error.maxCoeff() / reference;
  fit.rms_error = std::sqrt(error.squaredNorm() / static_cast<double>(error.size())) / reference;
}

struct Coefficients {
  std::vector<Complex> a;
  double condition_number = 0.0;
};

// min ||scaled x - rhs|| by complete orthogonal decomposition; a = scale .* x. The condition
// number is that of the column-scaled matrix, from its singular values.
template <typename Matrix, typename Vector>
Coefficients solve_scaled(const Matrix& scaled, const Vector& rhs, const Eigen::VectorXd& scale) {
  const Eigen::CompleteOrthogonalDecomposition<Matrix> decomposition(scaled);
  const Vector x = decomposition.solve(rhs);
  const Eigen::VectorXd singular = Eigen::JacobiSVD<Matrix>(scaled).singularValues();
  Coefficients result;
  const double smallest = singular(singular.size() - 1);
  result.condition_number =
      smallest > 0.0 ? singular(0) / smallest : std::numeric_limits<double>::infinity();
  result.a.resize(x.size());
  for (Eigen::Index j = 0; j < x.size(); ++j) result.a[j] = Complex(x(j)) * scale(j);
  return result;
}

// The linear least-squares problem for a at fixed mu (theory.md (3.3)), columns scaled to unit
// norm; for real a the real problem of stacked real and imaginary parts.
Coefficients solve_coefficients(const Eigen::MatrixXcd& design, const Eigen::VectorXcd& values,
                                bool real_coefficients) {
  Eigen::VectorXd scale(design.cols());
  for (Eigen::Index j = 0; j < design.cols(); ++j) {
    const double norm = design.col(j).norm();
    scale(j) = norm > 0.0 ? 1.0 / norm : 1.0;
  }
  const Eigen::MatrixXcd scaled = design * scale.asDiagonal();
  if (!real_coefficients) return solve_scaled(scaled, values, scale);
  Eigen::MatrixXd stacked(2 * scaled.rows(), scaled.cols());
  detail::stack_real_imag(scaled, stacked);
  Eigen::VectorXd stacked_values(2 * values.size());
  detail::stack_real_imag(values, stacked_values);
  return solve_scaled(stacked, stacked_values, scale);
}

RationalFit fit_with_poles(CoefficientForm form, const Eigen::VectorXcd& p,
                           const Eigen::VectorXcd& values, int poles,
                           const RationalFitOptions& options) {
  RationalFit fit;
  fit.form = form;
  fit.mu = detail::optimise_decay_rates(form, p, values, poles, options);
  const Eigen::MatrixXcd design = detail::design_matrix(form, p, fit.mu);
  Coefficients coefficients = solve_coefficients(design, values, options.real_coefficients);
  fit.a = std::move(coefficients.a);
  fit.condition_number = coefficients.condition_number;

  measure_error(design, values, fit);
  fit.meets_tolerance = fit.max_error <= options.tolerance;
  return fit;
}

// The fit with the given real and complex decay rates (theory.md (11.16)): linear least squares
// for a; at real phases a conjugate pair's two coefficients c +- j d from the real unknowns
// c, d of the columns f(nu) + f(conj nu) and j (f(nu) - f(conj nu)).
RationalFit fit_with_decay_rates(CoefficientForm form, const Eigen::VectorXcd& p,
                                 const Eigen::VectorXcd& values, const detail::DecayRates& rates,
                                 const RationalFitOptions& options) {
  RationalFit fit;
  fit.form = form;
  fit.mu = rates.mu;
  fit.nu = rates.nu;
  const Eigen::MatrixXcd design = detail::design_matrix(form, p, fit.mu, fit.nu);
  const Eigen::Index first = coefficient_count(form, fit.poles());
  const Complex j(0.0, 1.0);
  Eigen::MatrixXcd combined = design;
  if (options.real_coefficients) {
    for (Eigen::Index c = first; c + 1 < design.cols(); c += 2) {
      combined.col(c) = design.col(c) + design.col(c + 1);
      combined.col(c + 1) = j * (design.col(c) - design.col(c + 1));
    }
  }
  const Eigen::VectorXcd w = detail::sample_weights(values).cast<Complex>();
  Coefficients coefficients = solve_coefficients(w.asDiagonal() * combined, w.cwiseProduct(values),
                                                 options.real_coefficients);
  fit.a = std::move(coefficients.a);
  if (options.real_coefficients) {
    for (Eigen::Index c = first; c + 1 < design.cols(); c += 2) {
      const Complex sum = fit.a[c], difference = fit.a[c + 1];
      fit.a[c] = sum + j * difference;
      fit.a[c + 1] = sum - j * difference;
    }
  }
  fit.condition_number = coefficients.condition_number;
  measure_error(design, values, fit);
  fit.meets_tolerance = fit.max_error <= options.damped_tolerance;
  return fit;
}

// The damped-harmonic fit of the fewest poles (2, 4, ...) meeting damped_tolerance, the best
// relocation of each order; the best fit found if none meets it.
RationalFit damped_harmonic_fit(CoefficientForm form, const Eigen::VectorXcd& p,
                                const Eigen::VectorXcd& values, const RationalFitOptions& options) {
  const int terms = detail::polynomial_terms(form);
  const Eigen::Index equations = options.real_coefficients ? 2 * p.size() : p.size();
  RationalFit best;
  best.max_error = std::numeric_limits<double>::infinity();
  for (int poles = 2; poles <= options.max_damped_poles; poles += 2) {
    if (2 * poles + terms > equations) break;
    for (const detail::DecayRates& rates : detail::relocated_decay_rates(
             p, values, terms, poles, options.real_coefficients, options)) {
      RationalFit fit = fit_with_decay_rates(form, p, values, rates, options);
      if (fit.max_error < best.max_error) best = std::move(fit);
    }
    if (best.meets_tolerance) break;
  }
  return best;
}

// Two neighbouring decay rates held at the minimum ratio: the optimum lies on the constraint,
// where the fit mimics a double pole and one order more usually does better.
bool crowds_separation_bound(const RationalFit& fit, double min_pole_ratio) {
  constexpr double kOnBound = 1e-6;
  for (int i = 1; i < fit.poles(); ++i) {
    if (fit.mu[i] <= fit.mu[i - 1] * min_pole_ratio * (1.0 + kOnBound)) return true;
  }
  return false;
}

}  // namespace

Complex RationalFit::operator()(Complex k) const {
  const int lags = poles();
  const int fixed = coefficient_count(form, lags);
  if (static_cast<int>(a.size()) != coefficient_count(form, lags, damped_terms())) {
    throw std::invalid_argument("rational fit: " + std::to_string(a.size()) +
                                " coefficients do not match " + std::to_string(lags) +
                                " poles and " + std::to_string(damped_terms()) +
                                " damped-harmonic terms");
  }
  const Complex p = Complex(0.0, 1.0) * k;
  Complex value = a[0];
  for (int i = 0; i < lags; ++i) value += a[1 + i] * detail::lag_term(form, p, mu[i]);
  for (int power = 1; power < detail::polynomial_terms(form); ++power) {
    value += a[lags + power] * detail::polynomial_term(p, power);
  }
  for (int j = 0; j < damped_terms(); ++j) value += a[fixed + j] * detail::lag_term(form, p, nu[j]);
  return value;
}

RationalFit fit_rational(CoefficientForm form, const std::vector<double>& k,
                         const std::vector<Complex>& values, const RationalFitOptions& options) {
  validate(form, k, values, options);
  Eigen::VectorXcd p(k.size());
  for (std::size_t n = 0; n < k.size(); ++n) p(n) = Complex(0.0, k[n]);
  const Eigen::VectorXcd samples = Eigen::Map<const Eigen::VectorXcd>(values.data(), values.size());
  if (options.damped_harmonic) return damped_harmonic_fit(form, p, samples, options);
  if (options.poles > 0) return fit_with_poles(form, p, samples, options.poles, options);
  // The fewest poles meeting the tolerance; when those crowd the separation bound, the next
  // order too, and the better of the two.
  RationalFit fit;
  for (int poles = 1; poles <= detail::kMaxPoles; ++poles) {
    fit = fit_with_poles(form, p, samples, poles, options);
    if (!fit.meets_tolerance) continue;
    if (poles < detail::kMaxPoles && crowds_separation_bound(fit, options.min_pole_ratio)) {
      RationalFit next = fit_with_poles(form, p, samples, poles + 1, options);
      if (next.max_error < fit.max_error) fit = std::move(next);
    }
    break;
  }
  return fit;
}

RationalFit conjugate(const RationalFit& fit) {
  RationalFit mirrored = fit;
  for (Complex& coefficient : mirrored.a) coefficient = std::conj(coefficient);
  for (Complex& rate : mirrored.nu) rate = std::conj(rate);
  return mirrored;
}

}  // namespace indicial
