#include "indicial/stability.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "indicial/cascade.h"
#include "rotor_structure.h"

namespace indicial {
namespace {

using Eigen::MatrixXcd;
using Eigen::VectorXcd;

// z' = A z in engine units for the traveling waves `ibpas`; per wave the states are
// [H, A, H', A', lag states of that wave].
struct AeroelasticSystem {
  MatrixXcd a;
  std::vector<int> ibpas;
  std::vector<int> offset;       // first state of each wave
  std::vector<double> scale;     // per state, to a common velocity (structural share)
  std::vector<bool> structural;  // per state: H, A, H', A'
};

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

AeroelasticSystem assemble(const detail::RotorStructure& structure, const AeroStateSpace& aero,
                           const std::vector<int>& ibpas) {
  const int waves = static_cast<int>(ibpas.size());
  const int blades = aero.blades;
  const double omega0 = reference_frequency(structure.mean);
  AeroelasticSystem system;
  system.ibpas = ibpas;
  int size = 0;
  for (int l : ibpas) {
    system.offset.push_back(size);
    const int lags = aero.first_channel[l + 1] - aero.first_channel[l];
    size += 4 + lags;
    for (double s : {omega0, omega0, 1.0, 1.0}) {
      system.scale.push_back(s);
      system.structural.push_back(true);
    }
    for (int i = aero.first_channel[l]; i < aero.first_channel[l + 1]; ++i) {
      const LagChannel& channel = aero.channels[i];
      system.scale.push_back(channel.decay_rate * (channel.dof == 0 ? 1.0 : omega0));
      system.structural.push_back(false);
    }
  }
  // Mass * [H'', A''] = forces: mass and force operator over all waves.
  MatrixXcd mass = MatrixXcd::Zero(2 * waves, 2 * waves);
  MatrixXcd force = MatrixXcd::Zero(2 * waves, size);
  for (int w = 0; w < waves; ++w) {
    const int l = ibpas[w], o = system.offset[w];
    mass.block<2, 2>(2 * w, 2 * w) = structure.mean.mass.cast<Complex>() - aero.added_mass[l];
    force.block<2, 2>(2 * w, o) = aero.position_gain[l] - structure.mean.stiffness.cast<Complex>();
    force.block<2, 2>(2 * w, o + 2) = aero.velocity_gain[l];
    for (int i = aero.first_channel[l]; i < aero.first_channel[l + 1]; ++i) {
      force(2 * w + aero.channels[i].force, o + 4 + i - aero.first_channel[l]) +=
          aero.channels[i].gain;
    }
    if (!structure.mistuned()) continue;
    for (int v = 0; v < waves; ++v) {
      const int q = ((l - ibpas[v]) % blades + blades) % blades;
      mass.block<2, 2>(2 * w, 2 * v) += mistuning_harmonic(structure.mass_deviation, q);
      force.block<2, 2>(2 * w, system.offset[v]) -=
          mistuning_harmonic(structure.stiffness_deviation, q);
    }
  }
  const MatrixXcd acceleration = mass.partialPivLu().solve(force);
  system.a = MatrixXcd::Zero(size, size);
  for (int w = 0; w < waves; ++w) {
    const int l = ibpas[w], o = system.offset[w];
    system.a(o, o + 2) = 1.0;
    system.a(o + 1, o + 3) = 1.0;
    system.a.row(o + 2) = acceleration.row(2 * w);
    system.a.row(o + 3) = acceleration.row(2 * w + 1);
    for (int i = aero.first_channel[l]; i < aero.first_channel[l + 1]; ++i) {
      const int row = o + 4 + i - aero.first_channel[l];
      system.a(row, row) = -aero.channels[i].decay_rate;
      system.a(row, aero.channels[i].dof == 0 ? o + 2 : o + 1) += 1.0;
    }
  }
  return system;
}

struct Eigensystem {
  VectorXcd eigenvalues;  // engine units
  MatrixXcd eigenvectors;
  std::vector<bool> structural;
  std::vector<double> share;
};

Eigensystem solve(const AeroelasticSystem& system) {
  Eigen::ComplexEigenSolver<MatrixXcd> solver(system.a, true);
  if (solver.info() != Eigen::Success) {
    throw std::runtime_error("the aeroelastic eigenvalue problem did not converge");
  }
  Eigensystem eigen{solver.eigenvalues(), solver.eigenvectors(), {}, {}};
  const int size = static_cast<int>(system.a.rows());
  for (int k = 0; k < size; ++k) {
    double blade = 0.0, total = 0.0;
    for (int i = 0; i < size; ++i) {
      const double part = std::norm(system.scale[i] * eigen.eigenvectors(i, k));
      total += part;
      if (system.structural[i]) blade += part;
    }
    eigen.share.push_back(total > 0.0 ? blade / total : 0.0);
  }
  std::vector<int> order(size);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int i, int j) { return eigen.share[i] > eigen.share[j]; });
  eigen.structural.assign(size, false);
  const int structural = 4 * static_cast<int>(system.ibpas.size());
  for (int k = 0; k < std::min(structural, size); ++k) eigen.structural[order[k]] = true;
  return eigen;
}

AeroelasticMode mode_of(Complex engine_eigenvalue, double share, const FlowConditions& flow) {
  AeroelasticMode mode;
  mode.eigenvalue = engine_eigenvalue * (flow.velocity / flow.chord);
  mode.frequency_hz = mode.eigenvalue.imag() / (2.0 * kPi);
  mode.damping_ratio = -mode.eigenvalue.real() / std::abs(mode.eigenvalue);
  if (mode.eigenvalue.real() < 0.0) mode.decay_time = -1.0 / mode.eigenvalue.real();
  mode.structural_share = share;
  return mode;
}

std::vector<AeroelasticMode> structural_modes(const Eigensystem& eigen,
                                              const FlowConditions& flow) {
  std::vector<AeroelasticMode> modes;
  for (int k = 0; k < eigen.eigenvalues.size(); ++k) {
    if (eigen.structural[k] && eigen.eigenvalues[k].imag() > 0.0) {
      modes.push_back(mode_of(eigen.eigenvalues[k], eigen.share[k], flow));
    }
  }
  std::sort(modes.begin(), modes.end(), [](const AeroelasticMode& a, const AeroelasticMode& b) {
    return a.frequency_hz < b.frequency_hz;
  });
  return modes;
}

std::vector<int> all_ibpas(int blades) {
  std::vector<int> ibpas(blades);
  std::iota(ibpas.begin(), ibpas.end(), 0);
  return ibpas;
}

// The initial state of the waves of `system` (SPEC 6 start: steady lag states).
VectorXcd initial_state(const AeroelasticSystem& system, const AeroStateSpace& aero,
                        const InitialConditions& initial, const FlowConditions& flow) {
  const int blades = aero.blades;
  const double c = flow.chord, u = flow.velocity;
  const std::vector<const std::vector<double>*> fields = {&initial.h, &initial.alpha,
                                                          &initial.h_dot, &initial.alpha_dot};
  const double scales[] = {1.0 / c, 1.0, 1.0 / u, c / u};
  VectorXcd z = VectorXcd::Zero(system.a.rows());
  for (std::size_t w = 0; w < system.ibpas.size(); ++w) {
    const int l = system.ibpas[w], o = system.offset[w];
    for (int f = 0; f < 4; ++f) {
      const auto& values = *fields[f];
      if (values.empty()) continue;
      if (static_cast<int>(values.size()) != blades) {
        throw std::invalid_argument("initial conditions need one entry per blade (" +
                                    std::to_string(blades) + ")");
      }
      for (int n = 0; n < blades; ++n) {
        z[o + f] += values[n] * scales[f] *
                    std::polar(1.0 / blades, -2.0 * kPi * ((n * l) % blades) / blades);
      }
    }
    for (int i = aero.first_channel[l]; i < aero.first_channel[l + 1]; ++i) {
      if (aero.channels[i].dof == 1) {
        z[o + 4 + i - aero.first_channel[l]] = z[o + 1] / aero.channels[i].decay_rate;
      }
    }
  }
  return z;
}

}  // namespace

std::vector<IbpaModes> tuned_rotor_modes(const BladeProperties& blade, const FlowConditions& flow,
                                         const RotorAeroModel& model, bool coupling) {
  validate(flow);
  const detail::RotorStructure structure({blade}, flow);
  const AeroStateSpace aero = realise(model, coupling, model.blades());
  std::vector<IbpaModes> result;
  for (int l = 0; l < model.blades(); ++l) {
    result.push_back(
        {model.ibpas[l].ibpa, structural_modes(solve(assemble(structure, aero, {l})), flow)});
  }
  return result;
}

std::vector<AeroelasticMode> rotor_modes(const std::vector<BladeProperties>& blades,
                                         const FlowConditions& flow, const RotorAeroModel& model,
                                         bool coupling) {
  validate(flow);
  if (static_cast<int>(blades.size()) != model.blades()) {
    throw std::invalid_argument("the rotor has " + std::to_string(blades.size()) +
                                " blades but the aerodynamic model " +
                                std::to_string(model.blades()) + " phase angles");
  }
  const detail::RotorStructure structure(blades, flow);
  const AeroStateSpace aero = realise(model, coupling, model.blades());
  return structural_modes(solve(assemble(structure, aero, all_ibpas(model.blades()))), flow);
}

std::vector<BladeDecayTimes> eigen_decay_times(const std::vector<BladeProperties>& blades,
                                               const FlowConditions& flow,
                                               const RotorAeroModel& model,
                                               const InitialConditions& initial, bool coupling) {
  validate(flow);
  const int b = model.blades();
  if (static_cast<int>(blades.size()) != b) {
    throw std::invalid_argument("the rotor has " + std::to_string(blades.size()) +
                                " blades but the aerodynamic model " + std::to_string(b) +
                                " phase angles");
  }
  const detail::RotorStructure structure(blades, flow);
  const AeroStateSpace aero = realise(model, coupling, b);
  std::vector<std::vector<int>> groups;
  if (structure.mistuned()) {
    groups.push_back(all_ibpas(b));
  } else {
    for (int l = 0; l < b; ++l) groups.push_back({l});
  }
  // Per blade and DOF: amplitude and decay time of the dominant mode.
  std::vector<double> largest(2 * b, 0.0);
  std::vector<std::optional<double>> decay(2 * b);
  for (const auto& group : groups) {
    const AeroelasticSystem system = assemble(structure, aero, group);
    const Eigensystem eigen = solve(system);
    const VectorXcd modal =
        eigen.eigenvectors.partialPivLu().solve(initial_state(system, aero, initial, flow));
    for (int k = 0; k < eigen.eigenvalues.size(); ++k) {
      if (!eigen.structural[k]) continue;
      const AeroelasticMode mode = mode_of(eigen.eigenvalues[k], eigen.share[k], flow);
      for (int n = 0; n < b; ++n) {
        for (int dof = 0; dof < 2; ++dof) {
          Complex blade_amplitude = 0.0;
          for (std::size_t w = 0; w < group.size(); ++w) {
            blade_amplitude += eigen.eigenvectors(system.offset[w] + dof, k) *
                               std::polar(1.0, 2.0 * kPi * ((n * group[w]) % b) / b);
          }
          const double amplitude = std::abs(modal[k] * blade_amplitude);
          if (amplitude > largest[2 * n + dof]) {
            largest[2 * n + dof] = amplitude;
            decay[2 * n + dof] = mode.decay_time;
          }
        }
      }
    }
  }
  // A DOF that the start leaves at rest (round-off amplitudes only) has no decay time.
  const double threshold = 1e-10 * *std::max_element(largest.begin(), largest.end());
  std::vector<BladeDecayTimes> result(b);
  for (int n = 0; n < b; ++n) {
    if (largest[2 * n] > threshold) result[n].bending = decay[2 * n];
    if (largest[2 * n + 1] > threshold) result[n].torsion = decay[2 * n + 1];
  }
  return result;
}

}  // namespace indicial
