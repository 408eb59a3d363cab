#include "compressible_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "compressible_kernel.h"
#include "glauert_log_integrals.h"
#include "indicial/coefficient_envelope.h"
#include "radiated_modes.h"

namespace indicial {
namespace {

using Complex = std::complex<double>;
const Complex kI(0.0, 1.0);

std::vector<double> midpoints(int points) {
  std::vector<double> theta(points);
  for (int a = 0; a < points; ++a) theta[a] = (a + 0.5) * kPi / points;
  return theta;
}

double chord_position(double theta) { return 0.5 * (1.0 - std::cos(theta)); }

}  // namespace

CompressibleSolver::CompressibleSolver(const Cascade& cascade, double ibpa, int terms)
    : cascade_(cascade), ibpa_(ibpa), terms_(terms) {
  const int field_points = 2 * terms + 16;  // even: no field point meets a source point
  const std::vector<double> theta = midpoints(field_points);
  const std::vector<double> phi = midpoints(field_points + 1);
  projector_.resize(terms, field_points);
  for (int a = 0; a < field_points; ++a) {
    field_.push_back(chord_position(theta[a]));
    for (int m = 0; m < terms; ++m) {
      projector_(m, a) = kPi / field_points * std::cos(m * theta[a]);
    }
  }
  basis_.resize(phi.size(), terms);
  for (std::size_t b = 0; b < phi.size(); ++b) {
    source_.push_back(chord_position(phi[b]));
    const double weight = kPi / static_cast<double>(phi.size());
    basis_(b, 0) = weight * (1.0 + std::cos(phi[b]));
    for (int n = 1; n < terms; ++n) basis_(b, n) = weight * std::sin(n * phi[b]) * std::sin(phi[b]);
  }
  closest_ = std::numeric_limits<double>::infinity();
  for (double x : field_) {
    for (double xi : source_) closest_ = std::min(closest_, std::abs(x - xi));
  }

  // -(b/2 pi) int dp/(x - xi): Glauert's integrals, as for the incompressible bound vorticity.
  const CompressibleKernel steady_kernel(cascade, ibpa, 0.0, 1.0);
  const double b = steady_kernel.compressibility();
  Eigen::MatrixXcd own = Eigen::MatrixXcd::Zero(terms, terms);
  own(0, 0) = -kPi * b;
  for (int n = 1; n < terms; ++n) own(n, n) = 0.5 * kPi * b;
  Eigen::MatrixXcd others(field_.size(), source_.size());
  for (std::size_t a = 0; a < field_.size(); ++a) {
    for (std::size_t j = 0; j < source_.size(); ++j) {
      others(a, j) = steady_kernel.steady_others(field_[a] - source_[j]);
    }
  }
  steady_ = own + projector_ * others * basis_;
  log_ = log_kernel_projection(terms);
  x_log_ = x_log_kernel_projection(terms);
  lift_ = basis_.colwise().sum();
  Eigen::RowVectorXd position(source_.size());
  for (std::size_t j = 0; j < source_.size(); ++j) position(j) = source_[j];
  first_moment_ = position * basis_;
}

Eigen::MatrixXcd CompressibleSolver::pressure_jumps(double k,
                                                    const Eigen::MatrixXcd& upwash) const {
  const CompressibleKernel kernel(cascade_, ibpa_, k, closest_);
  const Eigen::MatrixXcd remainder = kernel.remainder_matrix(field_, source_);
  evaluations_ += static_cast<std::int64_t>(remainder.size()) * kernel.modes();
  const Eigen::MatrixXcd system = steady_ + projector_ * remainder * basis_ +
                                  kernel.log_coefficient() * log_ +
                                  kernel.x_log_coefficient() * x_log_;
  return Eigen::PartialPivLU<Eigen::MatrixXcd>(system).solve(projector_ * upwash);
}

// L = int dp, M = int dp (x - x_ea) (nose down positive).
Complex CompressibleSolver::lift(const Eigen::VectorXcd& a) const { return (lift_ * a)(0); }

Complex CompressibleSolver::moment(const Eigen::VectorXcd& a) const {
  return Complex((first_moment_ * a)(0)) - cascade_.elastic_axis * lift(a);
}

Eigen::MatrixXcd CompressibleSolver::upwash(double k, bool gust) const {
  // hdot = 1: 1; alpha = 1: 1 + j k (x - x_ea); the gust: -exp(-j k x).
  Eigen::MatrixXcd w(field_.size(), gust ? 3 : 2);
  for (std::size_t a = 0; a < field_.size(); ++a) {
    w(a, 0) = 1.0;
    w(a, 1) = 1.0 + kI * k * (field_[a] - cascade_.elastic_axis);
    if (gust) w(a, 2) = -std::exp(-kI * k * field_[a]);
  }
  return w;
}

UnsteadyCoefficients CompressibleSolver::at(double k) const {
  const Eigen::MatrixXcd a = pressure_jumps(k, upwash(k, false));
  return {lift(a.col(0)), lift(a.col(1)), moment(a.col(0)), moment(a.col(1))};
}

GustCoefficients CompressibleSolver::gust(double k) const {
  const Eigen::VectorXcd a = pressure_jumps(k, upwash(k, true).col(2)).col(0);
  return {lift(a), moment(a)};
}

CompressibleSolver::Response CompressibleSolver::response(double k) const {
  const Eigen::MatrixXcd a = pressure_jumps(k, upwash(k, true));
  return {{lift(a.col(0)), lift(a.col(1)), moment(a.col(0)), moment(a.col(1))},
          {lift(a.col(2)), moment(a.col(2))},
          radiated_modes(cascade_, ibpa_, k, a)};
}

}  // namespace indicial
