#include "aeroelastic_system.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "coupling_waves.h"
#include "indicial/cascade.h"
#include "indicial/input_error.h"

namespace indicial::detail {
namespace {

// (1/B) sum_n deviation_n exp(-j n beta_q): a mistuning pattern seen by the waves l - m = q.
Eigen::Matrix2cd mistuning_harmonic(const std::vector<Eigen::Matrix2d>& deviation, int q) {
  const int b = static_cast<int>(deviation.size());
  Eigen::Matrix2cd sum = Eigen::Matrix2cd::Zero();
  for (int n = 0; n < b; ++n) {
    sum += deviation[n].cast<Complex>() * std::polar(1.0 / b, -2.0 * kPi * ((n * q) % b) / b);
  }
  return sum;
}

double reference_frequency(const StructuralMatrices& mean) {
  return std::sqrt(
      std::sqrt(mean.stiffness(0, 0) / mean.mass(0, 0) * mean.stiffness(1, 1) / mean.mass(1, 1)));
}

// The coupling between blades as forces -K_c X - C_c X' (theory.md (5.19)): on each wave's own
// block, and between the waves too when the coupling is mistuned and `mistuning` is asked for.
void add_coupling(const RotorStructure& structure, bool mistuning, AeroelasticSystem& system) {
  const Eigen::MatrixXcd stiffness = coupling_in_waves(structure.coupling.stiffness, system.ibpas);
  const Eigen::MatrixXcd damping = coupling_in_waves(structure.coupling.damping, system.ibpas);
  if (mistuning && structure.coupling_mistuned) {
    system.stiffness_force -= stiffness;
    system.damping_force -= damping;
    return;
  }
  for (int w = 0; w < system.waves(); ++w) {
    system.stiffness_force.block<2, 2>(2 * w, 2 * w) -= stiffness.block<2, 2>(2 * w, 2 * w);
    system.damping_force.block<2, 2>(2 * w, 2 * w) -= damping.block<2, 2>(2 * w, 2 * w);
  }
}

// The mistuning of the blades as the coupling of the waves l and m through the pattern's
// harmonic q = l - m.
void add_mistuning(const RotorStructure& structure, int blades, AeroelasticSystem& system) {
  const int waves = system.waves();
  const std::vector<int>& ibpas = system.ibpas;
  std::vector<Eigen::Matrix2cd> mass_harmonics, stiffness_harmonics;
  for (int q = 0; q < blades; ++q) {
    mass_harmonics.push_back(mistuning_harmonic(structure.mass_deviation, q));
    stiffness_harmonics.push_back(mistuning_harmonic(structure.stiffness_deviation, q));
  }
  for (int w = 0; w < waves; ++w) {
    for (int v = 0; v < waves; ++v) {
      const int q = ((ibpas[w] - ibpas[v]) % blades + blades) % blades;
      system.mass.block<2, 2>(2 * w, 2 * v) += mass_harmonics[q];
      system.stiffness_force.block<2, 2>(2 * w, 2 * v) -= stiffness_harmonics[q];
    }
  }
}

// The structure's matrices of `system`: the aerodynamic added mass and gains of each wave's block
// taken out again.
void keep_structure_alone(const AeroStateSpace& aero, AeroelasticSystem& system) {
  system.structure_mass = system.mass;
  system.structure_stiffness_force = system.stiffness_force;
  system.structure_damping_force = system.damping_force;
  for (int w = 0; w < system.waves(); ++w) {
    const int l = system.ibpas[w];
    system.structure_mass.block<2, 2>(2 * w, 2 * w) += aero.added_mass[l];
    system.structure_stiffness_force.block<2, 2>(2 * w, 2 * w) -= aero.position_gain[l];
    system.structure_damping_force.block<2, 2>(2 * w, 2 * w) -= aero.velocity_gain[l];
  }
}

// The 4 W eigenvalues of structure_mass X'' = structure_stiffness_force X +
// structure_damping_force X'.
Eigen::VectorXcd in_vacuum_eigenvalues(const AeroelasticSystem& system) {
  const int n = 2 * system.waves();
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu = system.structure_mass.partialPivLu();
  Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n).setIdentity();
  a.bottomLeftCorner(n, n) = lu.solve(system.structure_stiffness_force);
  a.bottomRightCorner(n, n) = lu.solve(system.structure_damping_force);
  return Eigen::ComplexEigenSolver<Eigen::MatrixXcd>(a, false).eigenvalues();
}

// The 4 W eigenvalues of largest share.
std::vector<bool> largest_shares(const Eigensystem& eigen, int count) {
  const int size = static_cast<int>(eigen.eigenvalues.size());
  std::vector<int> order(size);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int i, int j) { return eigen.share[i] > eigen.share[j]; });
  std::vector<bool> structural(size, false);
  for (int k = 0; k < std::min(count, size); ++k) structural[order[k]] = true;
  return structural;
}

// Each in-vacuum eigenvalue's nearest (relative distance) of share >= kBladeModeShare, nearest
// pairs first, one to one.
std::vector<bool> continued_in_vacuum(const Eigen::VectorXcd& in_vacuum, const Eigensystem& eigen) {
  struct Pair {
    double distance;
    int vacuum, mode;
  };
  std::vector<Pair> pairs;
  for (int v = 0; v < in_vacuum.size(); ++v) {
    for (int k = 0; k < eigen.eigenvalues.size(); ++k) {
      if (eigen.share[k] < kBladeModeShare) continue;
      pairs.push_back(
          {std::abs(eigen.eigenvalues[k] - in_vacuum[v]) / std::abs(in_vacuum[v]), v, k});
    }
  }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
  std::vector<bool> matched(in_vacuum.size(), false), structural(eigen.eigenvalues.size(), false);
  for (const Pair& pair : pairs) {
    if (matched[pair.vacuum] || structural[pair.mode]) continue;
    matched[pair.vacuum] = structural[pair.mode] = true;
  }
  return structural;
}

bool has_damped_harmonic_lags(const AeroelasticSystem& system) {
  return std::any_of(system.lags.begin(), system.lags.end(), [](const AeroelasticSystem::Lag& lag) {
    return lag.decay_rate.imag() != 0.0;
  });
}

}  // namespace

AeroelasticSystem assemble(const RotorStructure& structure, const AeroStateSpace& aero,
                           const std::vector<int>& ibpas, bool mistuning) {
  const int waves = static_cast<int>(ibpas.size());
  const int blades = aero.blades;
  const double omega0 = reference_frequency(structure.mean);
  AeroelasticSystem system;
  system.ibpas = ibpas;
  system.mass = Eigen::MatrixXcd::Zero(2 * waves, 2 * waves);
  system.stiffness_force = Eigen::MatrixXcd::Zero(2 * waves, 2 * waves);
  system.damping_force = Eigen::MatrixXcd::Zero(2 * waves, 2 * waves);
  for (int w = 0; w < waves; ++w) {
    const int l = ibpas[w];
    system.offset.push_back(system.size);
    for (double s : {omega0, omega0, 1.0, 1.0}) {
      system.scale.push_back(s);
      system.structural.push_back(true);
    }
    system.size += 4;
    system.mass.block<2, 2>(2 * w, 2 * w) =
        structure.mean.mass.cast<Complex>() - aero.added_mass[l];
    system.stiffness_force.block<2, 2>(2 * w, 2 * w) =
        aero.position_gain[l] - structure.mean.stiffness.cast<Complex>();
    system.damping_force.block<2, 2>(2 * w, 2 * w) = aero.velocity_gain[l];
    // The damped-harmonic lags of one coefficient (force, dof) together represent one
    // transfer function: in the structural share they weigh like one lag state (1/sqrt(count)).
    int damped[2][2] = {{0, 0}, {0, 0}};
    for (int i = aero.first_channel[l]; i < aero.first_channel[l + 1]; ++i) {
      const LagChannel& channel = aero.channels[i];
      if (channel.decay_rate.imag() != 0.0) ++damped[channel.force][channel.dof];
    }
    for (int i = aero.first_channel[l]; i < aero.first_channel[l + 1]; ++i) {
      const LagChannel& channel = aero.channels[i];
      system.lags.push_back({system.size, 2 * w + channel.force, 2 * w + channel.dof,
                             channel.dof == 0, channel.decay_rate, channel.gain});
      const double weight = channel.decay_rate.imag() == 0.0
                                ? 1.0
                                : 1.0 / std::sqrt(damped[channel.force][channel.dof]);
      system.scale.push_back(weight * std::abs(channel.decay_rate) *
                             (channel.dof == 0 ? 1.0 : omega0));
      system.structural.push_back(false);
      ++system.size;
    }
  }
  if (structure.coupled) add_coupling(structure, mistuning, system);
  if (mistuning && structure.mistuned()) add_mistuning(structure, blades, system);
  keep_structure_alone(aero, system);
  return system;
}

Eigen::MatrixXcd reduced_dynamics(const AeroelasticSystem& system, Complex sigma) {
  Eigen::MatrixXcd reduced =
      system.stiffness_force + sigma * system.damping_force - sigma * sigma * system.mass;
  for (const AeroelasticSystem::Lag& lag : system.lags) {
    reduced(lag.force, lag.input) +=
        lag.gain * (lag.bending ? sigma : Complex(1.0)) / (lag.decay_rate + sigma);
  }
  return reduced;
}

Eigen::MatrixXcd state_matrix(const AeroelasticSystem& system) {
  const int waves = system.waves();
  // force (2W x size): mass [H'', A''] = force z.
  Eigen::MatrixXcd force = Eigen::MatrixXcd::Zero(2 * waves, system.size);
  for (int v = 0; v < waves; ++v) {
    const int o = system.offset[v];
    force.middleCols<2>(o) = system.stiffness_force.middleCols<2>(2 * v);
    force.middleCols<2>(o + 2) = system.damping_force.middleCols<2>(2 * v);
  }
  for (const AeroelasticSystem::Lag& lag : system.lags) force(lag.force, lag.state) += lag.gain;
  const Eigen::MatrixXcd acceleration = system.mass.partialPivLu().solve(force);
  Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(system.size, system.size);
  for (int w = 0; w < waves; ++w) {
    const int o = system.offset[w];
    a(o, o + 2) = 1.0;
    a(o + 1, o + 3) = 1.0;
    a.row(o + 2) = acceleration.row(2 * w);
    a.row(o + 3) = acceleration.row(2 * w + 1);
  }
  for (const AeroelasticSystem::Lag& lag : system.lags) {
    const int o = system.offset[lag.input / 2];
    a(lag.state, lag.state) = Complex(0.0) - lag.decay_rate;  // +0 imaginary part for real mu
    a(lag.state, lag.bending ? o + 2 : o + 1) += 1.0;
  }
  return a;
}

double structural_share(const AeroelasticSystem& system, const Eigen::VectorXcd& eigenvector) {
  double blade = 0.0, total = 0.0;
  for (int i = 0; i < system.size; ++i) {
    const double part = std::norm(system.scale[i] * eigenvector[i]);
    total += part;
    if (system.structural[i]) blade += part;
  }
  return total > 0.0 ? blade / total : 0.0;
}

AeroelasticMode mode_of(Complex engine_eigenvalue, double share, const FlowConditions& flow) {
  AeroelasticMode mode;
  mode.eigenvalue = engine_eigenvalue * EngineUnits(flow).rate;
  mode.frequency_hz = mode.eigenvalue.imag() / (2.0 * kPi);
  mode.damping_ratio = -mode.eigenvalue.real() / std::abs(mode.eigenvalue);
  if (mode.eigenvalue.real() < 0.0) mode.decay_time = -1.0 / mode.eigenvalue.real();
  mode.structural_share = share;
  return mode;
}

Eigensystem solve(const AeroelasticSystem& system) {
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(state_matrix(system), true);
  if (solver.info() != Eigen::Success) {
    throw InputError("structure",
                     "the aeroelastic eigenvalue problem of this structure and flow did not "
                     "converge: bring the nondimensional structure (mass ratio, reduced "
                     "frequencies) nearer to 1");
  }
  Eigensystem eigen{solver.eigenvalues(), solver.eigenvectors(), {}, {}};
  const int size = system.size;
  for (int k = 0; k < size; ++k) {
    eigen.share.push_back(structural_share(system, eigen.eigenvectors.col(k)));
  }
  eigen.structural = has_damped_harmonic_lags(system)
                         ? continued_in_vacuum(in_vacuum_eigenvalues(system), eigen)
                         : largest_shares(eigen, 4 * system.waves());
  return eigen;
}

}  // namespace indicial::detail
