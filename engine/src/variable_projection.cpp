#include "variable_projection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>
#include <type_traits>

#include "rational_basis.h"

namespace indicial::detail {
namespace {

// Ranges of the decay rates relative to the largest sampled |k|.
constexpr double kStartLow = 1e-3;  // starts: [1e-3, 2] * max|k|, i.e. [0.01, 20] at k_max 10
constexpr double kStartHigh = 2.0;
constexpr double kBoundLow = 1e-3;  // the optimised decay rates stay in [1e-3, 10] * max|k|
constexpr double kBoundHigh = 10.0;
constexpr double kDistinctStarts = 0.5;  // refined starts differ by this much in some ln mu

// The feasible theta = ln mu: ascending with gaps >= gap, within [lower, upper].
struct PoleBounds {
  double gap;
  double lower;
  double upper;
};

// Euclidean projection onto the feasible set. With u_i = theta_i - i*gap it is the ordered
// cone intersected with a box: pool adjacent violators, then clip (exact for this set).
void project_onto_feasible(const PoleBounds& bounds, Eigen::VectorXd& theta) {
  const int poles = static_cast<int>(theta.size());
  std::array<double, kMaxPoles> block_sum{};
  std::array<int, kMaxPoles> block_size{};
  int blocks = 0;
  for (int i = 0; i < poles; ++i) {
    block_sum[blocks] = theta(i) - i * bounds.gap;
    block_size[blocks] = 1;
    ++blocks;
    while (blocks > 1 && block_sum[blocks - 2] * block_size[blocks - 1] >
                             block_sum[blocks - 1] * block_size[blocks - 2]) {
      block_sum[blocks - 2] += block_sum[blocks - 1];
      block_size[blocks - 2] += block_size[blocks - 1];
      --blocks;
    }
  }
  const double upper = bounds.upper - (poles - 1) * bounds.gap;
  for (int b = 0, i = 0; b < blocks; ++b) {
    const double u = std::clamp(block_sum[b] / block_size[b], bounds.lower, upper);
    for (int member = 0; member < block_size[b]; ++member, ++i) theta(i) = u + i * bounds.gap;
  }
}

// The constraints that bind at theta: those it meets (to kTight) and that the step would
// violate. Poles joined by a binding ratio form a block that moves as one; a block at a
// binding bound stays.
struct ActiveSet {
  int blocks = 0;
  std::array<int, kMaxPoles> block_of{};   // the block of each pole
  std::array<bool, kMaxPoles> at_bound{};  // per block
};

ActiveSet binding_constraints(const PoleBounds& bounds, const Eigen::VectorXd& theta,
                              const Eigen::VectorXd& step) {
  constexpr double kTight = 1e-10;
  const Eigen::Index poles = theta.size();
  ActiveSet active;
  for (Eigen::Index i = 0; i < poles; ++i) {
    const bool joined =
        i > 0 && theta(i) - theta(i - 1) <= bounds.gap + kTight && step(i) < step(i - 1);
    if (!joined) active.at_bound[active.blocks++] = false;
    active.block_of[i] = active.blocks - 1;
  }
  if (theta(0) <= bounds.lower + kTight && step(0) < 0.0) active.at_bound[0] = true;
  if (theta(poles - 1) >= bounds.upper - kTight && step(poles - 1) > 0.0) {
    active.at_bound[active.blocks - 1] = true;
  }
  return active;
}

// The damped Gauss-Newton step on the face of the feasible set that `active` names: poles of
// one block move together, blocks at a bound stay. Solves (S^T H S + damping) x = -S^T g for
// the free blocks, step = S x.
Eigen::VectorXd face_step(const Eigen::MatrixXd& normal, const Eigen::VectorXd& gradient,
                          double damping, const ActiveSet& active) {
  const Eigen::Index poles = gradient.size();
  std::array<int, kMaxPoles> variable_of{};
  int variables = 0;
  for (int b = 0; b < active.blocks; ++b) variable_of[b] = active.at_bound[b] ? -1 : variables++;
  Eigen::MatrixXd aggregation = Eigen::MatrixXd::Zero(poles, variables);
  for (Eigen::Index i = 0; i < poles; ++i) {
    const int variable = variable_of[active.block_of[i]];
    if (variable >= 0) aggregation(i, variable) = 1.0;
  }
  Eigen::MatrixXd system = aggregation.transpose() * normal * aggregation;
  system.diagonal().array() += damping;
  return -aggregation * system.ldlt().solve(aggregation.transpose() * gradient);
}

// The residual r(theta) = P_perp(A(mu)) y of the least-squares problem with the coefficients
// eliminated (variable projection). Scalar is Complex for complex a, double for real a (rows
// then hold real parts stacked on imaginary parts). The polynomial columns do not depend on
// mu and are projected out once.
template <typename Scalar>
class ProjectedResidual {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  static constexpr bool kReal = std::is_same_v<Scalar, double>;

  ProjectedResidual(CoefficientForm form, const Eigen::VectorXcd& p, const Eigen::VectorXcd& values,
                    int poles)
      : form_(form),
        p_(p),
        rows_(kReal ? 2 * p.size() : p.size()),
        column_(p.size()),
        lag_(rows_, poles),
        lag_basis_(rows_, poles),
        qr_(rows_, poles),
        projection_(poles),
        lag_coefficients_(poles),
        residual_(rows_),
        jacobian_(rows_, poles),
        workspace_(poles),
        mu_(poles) {
    const int terms = polynomial_terms(form);
    Eigen::MatrixXcd polynomial(p.size(), terms);
    for (Eigen::Index n = 0; n < p.size(); ++n) {
      for (int power = 0; power < terms; ++power)
        polynomial(n, power) = polynomial_term(p(n), power);
    }
    Matrix fixed(rows_, terms);
    load(polynomial, fixed);
    fixed.colwise().normalize();
    const Eigen::HouseholderQR<Matrix> fixed_qr(fixed);
    fixed_basis_ = fixed_qr.householderQ() * Matrix::Identity(rows_, terms);
    data_.resize(rows_);
    load(values, data_);
    project_out_fixed(data_);
    data_norm2_ = data_.squaredNorm();
  }

  // The data left after removing their best polynomial fit: the cost at mu = 0 or infinity.
  double data_norm2() const { return data_norm2_; }

  // ||r(theta)||^2.
  double cost(const Eigen::VectorXd& theta) {
    mu_ = theta.array().exp();
    for (Eigen::Index i = 0; i < mu_.size(); ++i) {
      for (Eigen::Index n = 0; n < p_.size(); ++n) column_(n) = lag_term(form_, p_(n), mu_(i));
      load(column_, lag_.col(i));
      project_out_fixed(lag_.col(i));
    }
    qr_.compute(lag_);
    lag_basis_.setIdentity();
    qr_.householderQ().applyThisOnTheLeft(lag_basis_, workspace_);
    projection_.noalias() = lag_basis_.adjoint() * data_;
    residual_ = data_;
    residual_.noalias() -= lag_basis_ * projection_;
    return residual_.squaredNorm();
  }

  // The Gauss-Newton model at the theta of the last cost(): normal = Re(J^H J) and
  // gradient = Re(J^H r), with Kaufman's Jacobian J_i = -P_perp (dA/dtheta_i) a.
  void linearise(Eigen::MatrixXd& normal, Eigen::VectorXd& gradient) {
    const Eigen::Index poles = mu_.size();
    lag_coefficients_ = qr_.matrixQR()
                            .topLeftCorner(poles, poles)
                            .template triangularView<Eigen::Upper>()
                            .solve(projection_);
    for (Eigen::Index i = 0; i < poles; ++i) {
      for (Eigen::Index n = 0; n < p_.size(); ++n) {
        column_(n) = mu_(i) * lag_term_rate_derivative(form_, p_(n), mu_(i));
      }
      load(column_, jacobian_.col(i));
      jacobian_.col(i) *= -lag_coefficients_(i);
      project_out_fixed(jacobian_.col(i));
      project_out_lag(jacobian_.col(i));
    }
    normal = (jacobian_.adjoint() * jacobian_).real();
    gradient = (jacobian_.adjoint() * residual_).real();
  }

 private:
  // Complex sample rows into rows of Scalar.
  template <typename Source, typename Target>
  static void load(const Source& complex_rows, Target&& target) {
    if constexpr (kReal) {
      stack_real_imag(complex_rows, target);
    } else {
      target = complex_rows;
    }
  }

  void project_out_fixed(Eigen::Ref<Vector> v) const {
    v -= fixed_basis_ * (fixed_basis_.adjoint() * v);
  }
  void project_out_lag(Eigen::Ref<Vector> v) const { v -= lag_basis_ * (lag_basis_.adjoint() * v); }

  CoefficientForm form_;
  Eigen::VectorXcd p_;
  Eigen::Index rows_;
  Matrix fixed_basis_;  // orthonormal basis of the polynomial columns
  Vector data_;         // the samples with the polynomial columns projected out
  double data_norm2_ = 0.0;
  Eigen::VectorXcd column_;
  Matrix lag_;        // lag columns with the polynomial columns projected out
  Matrix lag_basis_;  // their orthonormal basis (thin Q)
  Eigen::HouseholderQR<Matrix> qr_;
  Vector projection_;        // Q^H y
  Vector lag_coefficients_;  // a_1..a_I
  Vector residual_;
  Matrix jacobian_;
  Vector workspace_;
  Eigen::ArrayXd mu_;
};

// Levenberg-Marquardt on ||r(theta)||^2 with every trial projected onto the feasible set and
// the steps taken on the face of the binding constraints (so that poles held at the minimum
// ratio move together instead of zig-zagging); theta is refined in place and its cost returned.
template <typename Scalar>
double refine(ProjectedResidual<Scalar>& residual, const PoleBounds& bounds, int max_iterations,
              Eigen::VectorXd& theta) {
  constexpr double kExactFit = 1e-28;  // relative cost at which the data are reproduced
  constexpr double kSmallestStep = 1e-9;
  constexpr double kStalled = 1e-10;  // relative decrease that ends the refinement
  const double exact = kExactFit * residual.data_norm2();
  double cost = residual.cost(theta);
  Eigen::MatrixXd normal;
  Eigen::VectorXd gradient;
  Eigen::VectorXd trial(theta.size());
  ActiveSet unconstrained;
  unconstrained.blocks = static_cast<int>(theta.size());
  std::iota(unconstrained.block_of.begin(), unconstrained.block_of.end(), 0);
  residual.linearise(normal, gradient);
  double damping = 1e-3 * (normal.diagonal().maxCoeff() + 1e-300);
  for (int iteration = 0; iteration < max_iterations && cost > exact; ++iteration) {
    // The free step names the binding constraints; the step on their face follows.
    const Eigen::VectorXd free_step = face_step(normal, gradient, damping, unconstrained);
    trial =
        theta + face_step(normal, gradient, damping, binding_constraints(bounds, theta, free_step));
    project_onto_feasible(bounds, trial);
    const double step = (trial - theta).cwiseAbs().maxCoeff();
    if (!(step > kSmallestStep)) break;
    const double trial_cost = residual.cost(trial);
    if (trial_cost < cost) {
      const double decrease = cost - trial_cost;
      theta = trial;
      cost = trial_cost;
      if (decrease <= kStalled * cost) break;
      residual.linearise(normal, gradient);
      damping = std::max(damping / 5.0, 1e-12 * (normal.diagonal().maxCoeff() + 1e-300));
    } else {
      damping *= 4.0;
    }
  }
  return cost;
}

// ln mu of the log-spaced starting grid.
std::vector<double> starting_grid(double k_max, int points) {
  const double low = std::log(kStartLow * k_max);
  const double high = std::log(kStartHigh * k_max);
  std::vector<double> grid(points);
  for (int g = 0; g < points; ++g) {
    grid[g] = points == 1 ? 0.5 * (low + high) : low + (high - low) * g / (points - 1);
  }
  return grid;
}

// The ascending I-subsets of the grid, then log-uniform pseudo-random sets over its range.
std::vector<Eigen::VectorXd> starting_points(int poles, const std::vector<double>& grid,
                                             double k_max, const RationalFitOptions& options,
                                             const PoleBounds& bounds) {
  const int points = static_cast<int>(grid.size());
  std::vector<Eigen::VectorXd> starts;
  std::vector<int> subset(poles);
  std::iota(subset.begin(), subset.end(), 0);
  while (poles <= points) {
    Eigen::VectorXd theta(poles);
    for (int i = 0; i < poles; ++i) theta(i) = grid[subset[i]];
    project_onto_feasible(bounds, theta);
    starts.push_back(theta);
    int i = poles - 1;  // the next subset in lexicographic order
    while (i >= 0 && subset[i] == points - poles + i) --i;
    if (i < 0) break;
    ++subset[i];
    for (int j = i + 1; j < poles; ++j) subset[j] = subset[j - 1] + 1;
  }
  std::mt19937_64 generator(options.seed);
  std::uniform_real_distribution<double> log_rate(std::log(kStartLow * k_max),
                                                  std::log(kStartHigh * k_max));
  for (int s = 0; s < options.random_starts; ++s) {
    Eigen::VectorXd theta(poles);
    for (int i = 0; i < poles; ++i) theta(i) = log_rate(generator);
    std::sort(theta.begin(), theta.end());
    project_onto_feasible(bounds, theta);
    starts.push_back(theta);
  }
  return starts;
}

// Two poles held together at the minimum ratio are the typical poor local minimum (they mimic
// a double pole). The starts that move the upper pole of each such pair to every grid rate.
std::vector<Eigen::VectorXd> split_merged_poles(const Eigen::VectorXd& theta,
                                                const std::vector<double>& grid,
                                                const PoleBounds& bounds) {
  constexpr double kMerged = 1e-8;
  std::vector<Eigen::VectorXd> starts;
  for (Eigen::Index i = 1; i < theta.size(); ++i) {
    if (theta(i) - theta(i - 1) > bounds.gap + kMerged) continue;
    for (double rate : grid) {
      Eigen::VectorXd start = theta;
      start(i) = rate;
      std::sort(start.begin(), start.end());
      project_onto_feasible(bounds, start);
      starts.push_back(start);
    }
  }
  return starts;
}

struct Candidate {
  Eigen::VectorXd theta;
  double cost = INFINITY;
};

// Screen the starts by their cost, refine the best `count` mutually distinct ones and keep the
// best result in `best`.
template <typename Scalar>
void refine_best_starts(ProjectedResidual<Scalar>& residual, const PoleBounds& bounds,
                        const std::vector<Eigen::VectorXd>& starts, int count, int max_iterations,
                        Candidate& best) {
  std::vector<double> start_cost(starts.size());
  for (std::size_t s = 0; s < starts.size(); ++s) start_cost[s] = residual.cost(starts[s]);
  std::vector<std::size_t> order(starts.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t l, std::size_t r) { return start_cost[l] < start_cost[r]; });
  std::vector<std::size_t> chosen;
  for (std::size_t s : order) {
    if (static_cast<int>(chosen.size()) == count) break;
    const bool distinct = std::all_of(chosen.begin(), chosen.end(), [&](std::size_t c) {
      return (starts[s] - starts[c]).cwiseAbs().maxCoeff() > kDistinctStarts;
    });
    if (!distinct) continue;
    chosen.push_back(s);
    Eigen::VectorXd theta = starts[s];
    const double cost = refine(residual, bounds, max_iterations, theta);
    if (best.theta.size() == 0 || cost < best.cost) best = {theta, cost};
  }
}

// Multi-start search, then attempts to part merged poles while they pay.
template <typename Scalar>
Eigen::VectorXd search(CoefficientForm form, const Eigen::VectorXcd& p,
                       const Eigen::VectorXcd& values, int poles,
                       const RationalFitOptions& options) {
  constexpr int kSplitAttempts = 2;
  constexpr int kSplitStarts = 2;  // refined starts per attempt
  constexpr int kSplitRates = 8;   // grid rates a merged pole is moved to
  const double k_max = p.cwiseAbs().maxCoeff();
  const PoleBounds bounds{std::log(options.min_pole_ratio), std::log(kBoundLow * k_max),
                          std::log(kBoundHigh * k_max)};
  ProjectedResidual<Scalar> residual(form, p, values, poles);
  const std::vector<double> grid = starting_grid(k_max, options.grid_points);
  const std::vector<double> split_grid = starting_grid(k_max, kSplitRates);
  Candidate best;
  refine_best_starts(residual, bounds, starting_points(poles, grid, k_max, options, bounds),
                     options.refined_starts, options.max_iterations, best);
  for (int attempt = 0; attempt < kSplitAttempts; ++attempt) {
    const std::vector<Eigen::VectorXd> starts = split_merged_poles(best.theta, split_grid, bounds);
    if (starts.empty()) break;
    const double previous = best.cost;
    refine_best_starts(residual, bounds, starts, kSplitStarts, options.max_iterations, best);
    if (!(best.cost < previous)) break;
  }
  return best.theta;
}

}  // namespace

std::vector<double> optimise_decay_rates(CoefficientForm form, const Eigen::VectorXcd& p,
                                         const Eigen::VectorXcd& values, int poles,
                                         const RationalFitOptions& options) {
  const Eigen::VectorXd theta = options.real_coefficients
                                    ? search<double>(form, p, values, poles, options)
                                    : search<Complex>(form, p, values, poles, options);
  std::vector<double> mu(poles);
  for (int i = 0; i < poles; ++i) {
    mu[i] = std::exp(theta(i));
    if (i > 0) mu[i] = std::max(mu[i], mu[i - 1] * options.min_pole_ratio);
  }
  return mu;
}

}  // namespace indicial::detail
