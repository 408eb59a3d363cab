#include "indicial/coefficients.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "cascade_kernel.h"
#include "indicial/coefficient_envelope.h"
#include "indicial/input_error.h"
#include "own_wake.h"
#include "wake_field.h"

namespace indicial {
namespace {

using Complex = std::complex<double>;
const Complex kI(0.0, 1.0);

}  // namespace

struct CoefficientSolver::Setup {
  int terms;
  double elastic_axis;
  Eigen::MatrixXcd projector;  // (pi/Q) cos(m theta_a): samples at x_a -> Galerkin projections
  Eigen::PartialPivLU<Eigen::MatrixXcd> bound;  // own + other blades' bound vorticity
  Eigen::RowVectorXcd circulation;              // Gamma = int gamma
  Eigen::RowVectorXcd first_moment;             // int gamma x
  Eigen::RowVectorXcd second_moment;            // int gamma x^2
  Eigen::VectorXcd response_uniform;            // bound^-1 (projection of w = 1)
  Eigen::VectorXcd response_linear;             // bound^-1 (projection of w = x - x_ea)
  Eigen::VectorXd position;                     // the field points x_a
  WakeField wakes;                              // other wakes near, all wakes far
  std::shared_ptr<const OwnWake> own_wake;
  SolverWork work;

  Setup(int n, double x_ea, WakeField wake_field, std::shared_ptr<const OwnWake> own)
      : terms(n), elastic_axis(x_ea), wakes(std::move(wake_field)), own_wake(std::move(own)) {}
};

namespace {

std::vector<double> midpoint_angles(int points) {
  std::vector<double> theta(points);
  for (int a = 0; a < points; ++a) theta[a] = (a + 0.5) * kPi / points;
  return theta;
}

std::vector<double> chord_positions(const std::vector<double>& theta) {
  std::vector<double> x(theta.size());
  for (std::size_t a = 0; a < theta.size(); ++a) x[a] = 0.5 * (1.0 - std::cos(theta[a]));
  return x;
}

int galerkin_points(int terms) { return 2 * terms + 16; }

int resolved_terms(const Cascade& cascade, const CoefficientOptions& options) {
  if (!options.terms) return initial_galerkin_terms(cascade);
  const int most = kCoefficientEnvelope.max_terms;
  if (*options.terms < 4 || *options.terms > most) {
    throw InputError("options/terms", "terms must lie in [4, " + std::to_string(most) + "]");
  }
  return *options.terms;
}

const Cascade& checked(const Cascade& cascade, double max_reduced_frequency) {
  if (cascade.mach != 0.0) {
    throw std::invalid_argument(
        "the incompressible coefficient solver needs mach = 0 (coefficient_table and "
        "cascade_coefficients take any mach)");
  }
  check_coefficient_envelope(cascade, max_reduced_frequency);
  return cascade;
}

}  // namespace

std::vector<double> CoefficientSolver::field_points(int terms) {
  return chord_positions(midpoint_angles(galerkin_points(terms)));
}

CoefficientSolver::CoefficientSolver(const Cascade& cascade, double ibpa,
                                     double max_reduced_frequency,
                                     const CoefficientOptions& options)
    : CoefficientSolver(checked(cascade, max_reduced_frequency), ibpa,
                        resolved_terms(cascade, options), max_reduced_frequency, nullptr) {}

CoefficientSolver::CoefficientSolver(const Cascade& cascade, double ibpa, int terms,
                                     double max_reduced_frequency,
                                     std::shared_ptr<const OwnWake> own_wake) {
  const int n_terms = terms;
  const int points = galerkin_points(n_terms);
  const std::vector<double> theta = midpoint_angles(points);
  const std::vector<double> x = chord_positions(theta);
  const CascadeKernel kernel(cascade, ibpa);
  if (!own_wake) {
    own_wake = std::make_shared<OwnWake>(x, n_terms, kNearWakeLength, max_reduced_frequency);
  }
  setup_ = std::make_unique<Setup>(n_terms, cascade.elastic_axis,
                                   WakeField(kernel, x, kNearWakeLength, max_reduced_frequency),
                                   std::move(own_wake));
  Setup& s = *setup_;
  s.work = solver_work(cascade, n_terms, max_reduced_frequency);
  const double weight = kPi / points;

  // gamma dx = sum_n a_n B_n(phi) d phi, B_0 = 1 + cos phi, B_n = sin(n phi) sin(phi).
  Eigen::MatrixXcd basis(points, n_terms);
  s.projector.resize(n_terms, points);
  for (int a = 0; a < points; ++a) {
    basis(a, 0) = weight * (1.0 + std::cos(theta[a]));
    for (int n = 1; n < n_terms; ++n)
      basis(a, n) = weight * std::sin(n * theta[a]) * std::sin(theta[a]);
    for (int m = 0; m < n_terms; ++m) s.projector(m, a) = weight * std::cos(m * theta[a]);
  }

  // Own blade: -(1/2 pi) int gamma/(x - xi) = -a_0 + sum a_n cos(n theta) (Glauert integrals).
  Eigen::MatrixXcd system = Eigen::MatrixXcd::Zero(n_terms, n_terms);
  system(0, 0) = -kPi;
  for (int n = 1; n < n_terms; ++n) system(n, n) = 0.5 * kPi;
  // Other blades: -(1/2 pi) int gamma(xi) K_others(x - xi) dxi.
  Eigen::MatrixXcd others(points, points);
  for (int a = 0; a < points; ++a) {
    for (int b = 0; b < points; ++b) others(a, b) = kernel.others(x[a] - x[b]);
  }
  system -= (s.projector * others * basis) / (2.0 * kPi);
  s.bound.compute(system);

  s.position = Eigen::Map<const Eigen::VectorXd>(x.data(), points);
  const Eigen::VectorXcd position = s.position.cast<Complex>();
  s.circulation = basis.colwise().sum();
  s.first_moment = position.transpose() * basis;
  s.second_moment = position.array().square().matrix().transpose() * basis;
  s.response_uniform = s.bound.solve(s.projector * Eigen::VectorXcd::Ones(points));
  s.response_linear = s.bound.solve(
      s.projector * (position - Eigen::VectorXcd::Constant(points, cascade.elastic_axis)));
}

CoefficientSolver::~CoefficientSolver() = default;
CoefficientSolver::CoefficientSolver(CoefficientSolver&&) noexcept = default;
CoefficientSolver& CoefficientSolver::operator=(CoefficientSolver&&) noexcept = default;

int CoefficientSolver::terms() const { return setup_->terms; }
const SolverWork& CoefficientSolver::work() const { return setup_->work; }

Eigen::VectorXcd CoefficientSolver::own_wake_projection(Complex k) const {
  const Setup& s = *setup_;
  return (s.projector * s.own_wake->smooth_downwash(k) + s.own_wake->singular_projection(k)) /
         (2.0 * kPi);
}

UnsteadyCoefficients CoefficientSolver::at(Complex k) const {
  return loads(k, glauert_coefficients(k, own_wake_projection(k)));
}

GustCoefficients CoefficientSolver::gust(double k) const {
  const Eigen::VectorXcd a = gust_glauert_coefficients(k, own_wake_projection(k));
  return {lift(k, a), moment(k, a)};
}

namespace {

// The solution of the bound system plus the wakes' rank-one term u Gamma^T (Sherman-Morrison),
// given the bound system's solution `bound_response` and u's `wake_response`.
Eigen::VectorXcd with_wake(const Eigen::VectorXcd& bound_response,
                           const Eigen::VectorXcd& wake_response,
                           const Eigen::RowVectorXcd& circulation) {
  const Complex denominator = 1.0 + (circulation * wake_response)(0);
  const Complex gamma = (circulation * bound_response)(0);
  return bound_response - wake_response * (gamma / denominator);
}

}  // namespace

CoefficientSolver::GlauertCoefficients CoefficientSolver::glauert_coefficients(
    Complex k, const Eigen::VectorXcd& own_wake_projection) const {
  const Setup& s = *setup_;
  const Complex jk = kI * k;
  // Wake downwash (j k Gamma / 2 pi) W(x): a rank-one term u Gamma^T.
  const Eigen::VectorXcd wake_column =
      own_wake_projection + s.projector * s.wakes.downwash(k) / (2.0 * kPi);
  const Eigen::VectorXcd wake_response = s.bound.solve(wake_column);
  return {with_wake(s.response_uniform, wake_response, s.circulation),
          with_wake(s.response_uniform + jk * s.response_linear, wake_response, s.circulation)};
}

Eigen::VectorXcd CoefficientSolver::gust_glauert_coefficients(
    double k, const Eigen::VectorXcd& own_wake_projection) const {
  const Setup& s = *setup_;
  const Eigen::VectorXcd wake_column =
      own_wake_projection + s.projector * s.wakes.downwash(k) / (2.0 * kPi);
  // The blades induce -exp(-j k x), cancelling the gust's upwash on the reference blade.
  const Eigen::VectorXcd upwash = -(-kI * k * s.position.cast<Complex>()).array().exp();
  return with_wake(s.bound.solve(s.projector * upwash), s.bound.solve(wake_column), s.circulation);
}

// dp = gamma + j k int_0^x gamma: L = int dp, M = int dp (x - x_ea).
Complex CoefficientSolver::lift(Complex k, const Eigen::VectorXcd& a) const {
  const Setup& s = *setup_;
  const Complex gamma0 = (s.circulation * a)(0);
  const Complex gamma1 = (s.first_moment * a)(0);
  return gamma0 + kI * k * (gamma0 - gamma1);
}

Complex CoefficientSolver::moment(Complex k, const Eigen::VectorXcd& a) const {
  const Setup& s = *setup_;
  const double x_ea = s.elastic_axis;
  const Complex gamma0 = (s.circulation * a)(0);
  const Complex gamma1 = (s.first_moment * a)(0);
  const Complex gamma2 = (s.second_moment * a)(0);
  return gamma1 - x_ea * gamma0 + kI * k * (0.5 * (gamma0 - gamma2) - x_ea * (gamma0 - gamma1));
}

UnsteadyCoefficients CoefficientSolver::loads(Complex k,
                                              const GlauertCoefficients& solution) const {
  return {lift(k, solution.bending), lift(k, solution.pitching), moment(k, solution.bending),
          moment(k, solution.pitching)};
}

}  // namespace indicial
