#include "vector_fitting.h"

#include <algorithm>
#include <cmath>

#include "rational_basis.h"

namespace indicial::detail {
namespace {

// Magnitudes of the decay rates relative to the largest sampled |k|, as for the real lags.
constexpr double kRateLow = 1e-3;
constexpr double kRateHigh = 10.0;
// Oscillation frequencies stay inside the sampled band: |Im nu| <= kBandEdge * k_max. Beyond it
// the samples do not constrain a resonance, which could then couple with the blades as a
// spurious aeroelastic mode.
constexpr double kBandEdge = 1.0;
constexpr double kStartDamping = 0.1;  // damping ratio of the starting oscillations

struct Band {
  double k_max;
  double min_damping_ratio;
};

// The admissible decay rate nearest nu: decaying (Re nu > 0, unstable poles mirrored), damping
// ratio Re nu / |nu| at least the floor, |nu| within [kRateLow, kRateHigh] * k_max and
// |Im nu| <= kBandEdge * k_max.
Complex admissible(Complex nu, const Band& band) {
  nu = {std::abs(nu.real()), nu.imag()};
  const double magnitude = std::clamp(std::abs(nu), kRateLow * band.k_max, kRateHigh * band.k_max);
  double ratio = std::abs(nu) > 0.0 ? nu.real() / std::abs(nu) : 1.0;
  ratio = std::max(ratio, band.min_damping_ratio);
  const double sine = std::sqrt(std::max(0.0, 1.0 - ratio * ratio));
  const double frequency = std::min(magnitude * sine, kBandEdge * band.k_max);
  return {magnitude * ratio, std::copysign(frequency, nu.imag())};
}

// Starting rates: damped oscillations with frequencies evenly spread over [-k_max, k_max]
// (symmetric, so conjugate pairs for a real function).
std::vector<Complex> starting_rates(int poles, const Band& band) {
  std::vector<Complex> nu;
  const int pairs = poles / 2;
  for (int i = 0; i < pairs; ++i) {
    const double omega = band.k_max * (i + 0.5) / pairs;
    const Complex rate = admissible({kStartDamping * omega, omega}, band);
    nu.push_back(rate);
    nu.push_back(std::conj(rate));
  }
  return nu;
}

// The basis functions of the pole terms at the samples: 1/(p + nu_i), complex for a complex
// function; for a real function real rates give 1/(p + mu), a conjugate pair the real
// combinations 1/(p + nu) + 1/(p + conj nu) and j (1/(p + nu) - 1/(p + conj nu)).
Eigen::MatrixXcd pole_basis(const Eigen::VectorXcd& p, const DecayRates& rates) {
  const Eigen::Index rows = p.size();
  Eigen::MatrixXcd basis(rows, rates.mu.size() + rates.nu.size());
  Eigen::Index column = 0;
  for (double mu : rates.mu) basis.col(column++) = (p.array() + mu).inverse();
  for (std::size_t j = 0; j < rates.nu.size(); ++j) {
    basis.col(column++) = (p.array() + rates.nu[j]).inverse();
  }
  return basis;
}

void to_pair_combinations(const DecayRates& rates, Eigen::MatrixXcd& basis) {
  const Complex j(0.0, 1.0);
  for (std::size_t i = 0; i + 1 < rates.nu.size(); i += 2) {
    const Eigen::Index c = static_cast<Eigen::Index>(rates.mu.size() + i);
    const Eigen::VectorXcd first = basis.col(c), second = basis.col(c + 1);
    basis.col(c) = first + second;
    basis.col(c + 1) = j * (first - second);
  }
}

// Least squares [Phi, P, -diag(f) Phi] x = f (the linearised problem of vector fitting) with
// unit-norm columns; returns the weights of the scaling function sigma, the last block of x.
Eigen::VectorXd real_sigma_weights(const Eigen::MatrixXcd& system, const Eigen::VectorXcd& f,
                                   int poles) {
  Eigen::MatrixXd stacked(2 * system.rows(), system.cols());
  stack_real_imag(system, stacked);
  Eigen::VectorXd rhs(2 * f.size());
  stack_real_imag(f, rhs);
  const Eigen::VectorXd scale = stacked.colwise().norm().cwiseMax(1e-300).cwiseInverse();
  const Eigen::VectorXd x =
      Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(stacked * scale.asDiagonal())
          .solve(rhs)
          .cwiseProduct(scale);
  return x.tail(poles);
}

Eigen::VectorXcd complex_sigma_weights(const Eigen::MatrixXcd& system, const Eigen::VectorXcd& f,
                                       int poles) {
  const Eigen::VectorXd scale = system.colwise().norm().cwiseMax(1e-300).cwiseInverse();
  const Eigen::VectorXcd x =
      Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXcd>(system * scale.asDiagonal())
          .solve(f);
  return x.cwiseProduct(scale.cast<Complex>()).tail(poles);
}

// The zeros of sigma(p) = 1 + sum_i w_i phi_i(p), as decay rates: -eig(A - b w^T) with A, b a
// realisation of the basis (real blocks [[Re q, Im q], [-Im q, Re q]], b = (2, 0) for a pair
// at q = -nu in the real case).
DecayRates relocate(const DecayRates& rates, const Eigen::VectorXcd& p, const Eigen::VectorXcd& f,
                    int polynomial_terms, bool real_function, const Band& band) {
  const int poles = static_cast<int>(rates.mu.size() + rates.nu.size());
  Eigen::MatrixXcd basis = pole_basis(p, rates);
  if (real_function) to_pair_combinations(rates, basis);
  Eigen::MatrixXcd system(p.size(), 2 * poles + polynomial_terms);
  system.leftCols(poles) = basis;
  for (Eigen::Index n = 0; n < p.size(); ++n) {
    for (int t = 0; t < polynomial_terms; ++t) system(n, poles + t) = polynomial_term(p(n), t);
  }
  system.rightCols(poles) = -(f.asDiagonal() * basis);
  const Eigen::VectorXd w = sample_weights(f);
  system = w.cast<Complex>().asDiagonal() * system;
  const Eigen::VectorXcd weighted = w.cast<Complex>().cwiseProduct(f);
  DecayRates relocated;
  if (real_function) {
    const Eigen::VectorXd w = real_sigma_weights(system, weighted, poles);
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(poles, poles);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(poles);
    int i = 0;
    for (double mu : rates.mu) {
      a(i, i) = -mu;
      b(i++) = 1.0;
    }
    for (std::size_t j = 0; j + 1 < rates.nu.size(); j += 2, i += 2) {
      const Complex q = -rates.nu[j];
      a.block<2, 2>(i, i) << q.real(), q.imag(), -q.imag(), q.real();
      b(i) = 2.0;
    }
    const Eigen::VectorXcd zeros =
        Eigen::EigenSolver<Eigen::MatrixXd>(a - b * w.transpose(), false).eigenvalues();
    for (Eigen::Index z = 0; z < zeros.size(); ++z) {
      if (zeros(z).imag() == 0.0) {
        relocated.mu.push_back(admissible(-zeros(z), band).real());
      } else if (zeros(z).imag() < 0.0) {  // q = -nu with Im nu > 0, then its conjugate
        const Complex nu = admissible(-zeros(z), band);
        relocated.nu.push_back(nu);
        relocated.nu.push_back(std::conj(nu));
      }
    }
    std::sort(relocated.mu.begin(), relocated.mu.end());
  } else {
    const Eigen::VectorXcd w = complex_sigma_weights(system, weighted, poles);
    Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(poles, poles);
    for (int j = 0; j < poles; ++j) a(j, j) = -rates.nu[j];
    const Eigen::VectorXcd zeros = Eigen::ComplexEigenSolver<Eigen::MatrixXcd>(
                                       a - Eigen::VectorXcd::Ones(poles) * w.transpose(), false)
                                       .eigenvalues();
    for (Eigen::Index z = 0; z < zeros.size(); ++z) {
      relocated.nu.push_back(admissible(-zeros(z), band));
    }
  }
  return relocated;
}

}  // namespace

Eigen::VectorXd sample_weights(const Eigen::VectorXcd& f) {
  const double smallest = kSampleWeightFloor * f.cwiseAbs().maxCoeff();
  Eigen::VectorXd w(f.size());
  for (Eigen::Index n = 0; n < f.size(); ++n) w(n) = 1.0 / std::max(std::abs(f(n)), smallest);
  return w;
}

std::vector<DecayRates> relocated_decay_rates(const Eigen::VectorXcd& p,
                                              const Eigen::VectorXcd& values, int polynomial_terms,
                                              int poles, bool real_function,
                                              const RationalFitOptions& options) {
  const Band band{p.cwiseAbs().maxCoeff(), options.min_damping_ratio};
  DecayRates rates{{}, starting_rates(poles, band)};
  std::vector<DecayRates> iterates;
  for (int relocation = 0; relocation < options.relocations; ++relocation) {
    rates = relocate(rates, p, values, polynomial_terms, real_function, band);
    iterates.push_back(rates);
  }
  return iterates;
}

}  // namespace indicial::detail
