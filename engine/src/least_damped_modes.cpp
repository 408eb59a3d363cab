// The few least-damped modes of a mistuned rotor by shift-invert Arnoldi on the real system.
// The few least-damped modes of a mistuned rotor by shift-invert Arnoldi.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "aeroelastic_system.h"
#include "indicial/cascade.h"
#include "indicial/stability.h"
#include "mode_shape.h"

namespace indicial {
namespace {

using detail::AeroelasticSystem;
using detail::rotor_mode;
using Eigen::MatrixXcd;
using Eigen::VectorXcd;

// z = (A - sigma I)^-1 b, reduced to the blade states X = [H, A] of every wave:
//   V = b_X + sigma X,  y = (input - b_y) / (mu + sigma),  force z - sigma mass V = mass b_V,
//   [K + sigma D - sigma^2 mass + sum gain phi e_force e_input^T] X
//       = mass (b_V + sigma b_X) - D b_X - sum gain (b_input - b_y) / (mu + sigma) e_force,
// phi = sigma / (mu + sigma) for a bending lag (input H'), 1 / (mu + sigma) for a pitching one.
// One LU of the 2B x 2B matrix per shift; D is block diagonal, and so is the mass when only the
// stiffness is mistuned.
class ShiftInvert {
 public:
  ShiftInvert(const AeroelasticSystem& system, Complex sigma, bool dense_mass, bool dense_damping)
      : system_(system), sigma_(sigma), dense_mass_(dense_mass), dense_damping_(dense_damping) {
    lu_.compute(detail::reduced_dynamics(system_, sigma_));
  }

  VectorXcd operator()(const VectorXcd& b) const {
    const int waves = system_.waves();
    VectorXcd b_x(2 * waves), b_v(2 * waves);
    for (int w = 0; w < waves; ++w) {
      for (int d = 0; d < 2; ++d) {
        b_x[2 * w + d] = b[system_.offset[w] + d];
        b_v[2 * w + d] = b[system_.offset[w] + 2 + d];
      }
    }
    const VectorXcd velocity = b_v + sigma_ * b_x;
    VectorXcd rhs(2 * waves);
    if (dense_mass_) rhs = system_.mass * velocity;
    for (int w = 0; w < waves; ++w) {
      const auto block = Eigen::seqN(2 * w, 2);
      if (!dense_mass_) rhs(block) = system_.mass(block, block) * velocity(block);
      if (!dense_damping_) rhs(block) -= system_.damping_force(block, block) * b_x(block);
    }
    if (dense_damping_) rhs -= system_.damping_force * b_x;
    for (const AeroelasticSystem::Lag& lag : system_.lags) {
      const Complex constant = lag.bending ? b_x[lag.input] : Complex(0.0);
      rhs[lag.force] -= lag.gain * (constant - b[lag.state]) / (lag.decay_rate + sigma_);
    }
    const VectorXcd x = lu_.solve(rhs);
    VectorXcd z(system_.size);
    for (int w = 0; w < waves; ++w) {
      for (int d = 0; d < 2; ++d) {
        z[system_.offset[w] + d] = x[2 * w + d];
        z[system_.offset[w] + 2 + d] = b_x[2 * w + d] + sigma_ * x[2 * w + d];
      }
    }
    for (const AeroelasticSystem::Lag& lag : system_.lags) {
      const Complex input = lag.bending ? z[system_.offset[lag.input / 2] + 2] : x[lag.input];
      z[lag.state] = (input - b[lag.state]) / (lag.decay_rate + sigma_);
    }
    return z;
  }

 private:
  const AeroelasticSystem& system_;
  Complex sigma_;
  bool dense_mass_;
  bool dense_damping_;  // mistuned coupling dampers join the waves
  Eigen::PartialPivLU<MatrixXcd> lu_;
};

// The frequency [U/c] of the mean blade's least-damped tuned mode, over every phase angle.
double least_damped_tuned_frequency(const detail::RotorStructure& structure,
                                    const AeroStateSpace& aero, const FlowConditions& flow) {
  double frequency = 0.0, least = std::numeric_limits<double>::infinity();
  for (int l = 0; l < aero.blades; ++l) {
    const detail::Eigensystem eigen =
        detail::solve(detail::assemble(structure, aero, {l}, /*mistuning=*/false));
    for (int k = 0; k < eigen.eigenvalues.size(); ++k) {
      if (!eigen.structural[k] || eigen.eigenvalues[k].imag() <= 0.0) continue;
      const AeroelasticMode mode = detail::mode_of(eigen.eigenvalues[k], 1.0, flow);
      if (mode.damping_ratio < least) {
        least = mode.damping_ratio;
        frequency = eigen.eigenvalues[k].imag();
      }
    }
  }
  return frequency;
}

LeastDampedModes every_blade_mode(const AeroelasticSystem& system, const FlowConditions& flow,
                                  const Eigen::Vector2d& scale) {
  const detail::Eigensystem eigen = detail::solve(system);
  std::vector<std::pair<AeroelasticMode, int>> modes;
  for (int k = 0; k < eigen.eigenvalues.size(); ++k) {
    if (!eigen.structural[k] || eigen.eigenvalues[k].imag() <= 0.0) continue;
    modes.emplace_back(detail::mode_of(eigen.eigenvalues[k], eigen.share[k], flow), k);
  }
  std::sort(modes.begin(), modes.end(), [](const auto& a, const auto& c) {
    return a.first.damping_ratio < c.first.damping_ratio;
  });
  LeastDampedModes result;
  for (const auto& [mode, k] : modes) {
    result.modes.push_back(rotor_mode(system, eigen.eigenvectors.col(k), mode, scale));
  }
  result.krylov_dimension = 0;
  return result;
}

}  // namespace

LeastDampedModes least_damped_modes(const std::vector<BladeProperties>& blades,
                                    const FlowConditions& flow, const RotorAeroModel& model,
                                    bool coupling, int count, int dense_limit,
                                    const InterbladeCoupling& interblade) {
  const int b = model.blades();
  const detail::RotorStructure structure(blades, flow, b, interblade);
  const AeroStateSpace aero = realise(model, coupling, b);
  std::vector<int> ibpas(b);
  for (int l = 0; l < b; ++l) ibpas[l] = l;
  const AeroelasticSystem system = detail::assemble(structure, aero, ibpas);
  const Eigen::Vector2d scale = detail::strain_scale(blades, flow.chord);
  if (system.size <= dense_limit) return every_blade_mode(system, flow, scale);
  const double frequency = least_damped_tuned_frequency(structure, aero, flow);
  // Just right of the imaginary axis: the less damped of two modes at the same distance in
  // frequency is the nearer, up to growth rates of 1% of the frequency.
  const Complex sigma(0.01 * frequency, frequency);
  const ShiftInvert inverse(system, sigma, structure.mass_mistuned, structure.coupling_mistuned);

  // Arnoldi on (A - sigma)^-1 with classical Gram-Schmidt applied twice: (A - sigma)^-1 V_m =
  // V_m H_m + h e_m^T. A Ritz pair (theta, y) of H_m gives lambda = sigma + 1 / theta with the
  // residual |h y_m|; the basis grows in blocks of 8 until the least-damped converged blade mode
  // is the same at two sizes and at least `count` blade modes have converged.
  const int n = system.size;
  const int largest = std::min(n, std::max(400, 8 * b));
  MatrixXcd basis(n, largest + 1);
  MatrixXcd hessenberg = MatrixXcd::Zero(largest + 1, largest);
  for (int i = 0; i < n; ++i) basis(i, 0) = Complex(std::sin(1.3 * i + 0.7), std::cos(0.37 * i));
  basis.col(0).normalize();
  std::optional<Complex> previous_least;
  for (int m = 0; m < largest;) {
    VectorXcd w = inverse(basis.col(m));
    for (int pass = 0; pass < 2; ++pass) {
      const VectorXcd h = basis.leftCols(m + 1).adjoint() * w;
      w -= basis.leftCols(m + 1) * h;
      hessenberg.col(m).head(m + 1) += h;
    }
    const double norm = w.norm();
    hessenberg(m + 1, m) = norm;
    ++m;
    const bool invariant = norm <= 1e-14 * hessenberg.col(m - 1).head(m).norm();
    if (!invariant) basis.col(m) = w / norm;
    // A basis of the whole space (m = n) makes every Ritz pair an eigenpair, as does an
    // invariant subspace.
    const bool complete = invariant || m == n;
    if (!complete && m < largest && (m % 8 != 0 || m < 2 * count)) continue;

    Eigen::ComplexEigenSolver<MatrixXcd> ritz(hessenberg.topLeftCorner(m, m), true);
    std::vector<std::pair<AeroelasticMode, VectorXcd>> modes;
    for (int k = 0; k < m; ++k) {
      const Complex theta = ritz.eigenvalues()[k];
      const VectorXcd& y = ritz.eigenvectors().col(k);
      const bool converged = complete || norm * std::abs(y[m - 1]) <= 1e-10 * std::abs(theta);
      const Complex lambda = sigma + 1.0 / theta;
      if (!converged || lambda.imag() <= 0.0) continue;
      const VectorXcd z = basis.leftCols(m) * y;
      const double share = detail::structural_share(system, z);
      if (share < detail::kBladeModeShare) continue;  // a root of the lag states
      modes.emplace_back(detail::mode_of(lambda, share, flow), z);
    }
    std::sort(modes.begin(), modes.end(), [](const auto& a, const auto& c) {
      return a.first.damping_ratio < c.first.damping_ratio;
    });
    const bool settled =
        !modes.empty() && previous_least &&
        std::abs(modes[0].first.eigenvalue - *previous_least) <= 1e-9 * std::abs(*previous_least) &&
        static_cast<int>(modes.size()) >= std::min(count, 2 * b);
    if (!modes.empty()) previous_least = modes[0].first.eigenvalue;
    if (!settled && !complete) continue;
    if (modes.empty()) break;
    LeastDampedModes result;
    for (const auto& [mode, z] : modes) result.modes.push_back(rotor_mode(system, z, mode, scale));
    result.krylov_dimension = m;
    return result;
  }
  throw std::runtime_error("the shift-invert eigen-search did not settle within " +
                           std::to_string(largest) + " Arnoldi vectors");
}

RotorStability rotor_stability(const std::vector<BladeProperties>& blades,
                               const FlowConditions& flow, const RotorAeroModel& model,
                               bool coupling, const InterbladeCoupling& interblade) {
  RotorStability result;
  const int b = model.blades();
  result.mistuned = detail::RotorStructure(blades, flow, b, interblade).mistuned();
  if (result.mistuned) {
    // Every blade mode of positive frequency (2B of them), so that the least damped is among
    // them whatever the mistuning: a search for a few stops at the family nearest the shift.
    const LeastDampedModes search =
        least_damped_modes(blades, flow, model, coupling, 2 * b, 256, interblade);
    result.least_damped = search.modes.front();
    result.modes_examined = static_cast<int>(search.modes.size());
  } else {
    double least = std::numeric_limits<double>::infinity();
    for (const IbpaModes& wave :
         tuned_rotor_modes(blades.front(), flow, model, coupling, interblade)) {
      const int l = static_cast<int>(std::lround(wave.ibpa * b / (2.0 * kPi))) % b;
      result.modes_examined += static_cast<int>(wave.modes.size());
      for (const AeroelasticMode& mode : wave.modes) {
        if (mode.damping_ratio >= least) continue;
        least = mode.damping_ratio;
        result.least_damped = {mode, std::vector<double>(b, 1.0 / b), std::vector<double>(b, 0.0),
                               0, wave.ibpa};
        result.least_damped.ibpa_content[l] = 1.0;
      }
    }
  }
  result.stable = result.least_damped.mode.damping_ratio > 0.0;
  return result;
}

}  // namespace indicial
