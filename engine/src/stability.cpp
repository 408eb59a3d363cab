#include "indicial/stability.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "aeroelastic_system.h"
#include "indicial/cascade.h"
#include "indicial/input_error.h"
#include "mode_shape.h"
#include "rotor_structure.h"

namespace indicial {
namespace {

using detail::AeroelasticSystem;
using detail::assemble;
using detail::Eigensystem;
using detail::mode_of;
using detail::solve;
using Eigen::MatrixXcd;
using Eigen::VectorXcd;

// Throws InputError when a mode's frequency, damping or decay time is not a finite number.
void require_finite(const AeroelasticMode& mode) {
  const double decay = mode.decay_time.value_or(0.0);
  if (std::isfinite(std::abs(mode.eigenvalue)) && std::isfinite(mode.damping_ratio) &&
      std::isfinite(decay)) {
    return;
  }
  throw InputError("structure",
                   "a mode of this structure and flow is not a finite number: bring the "
                   "nondimensional structure (mass ratio, reduced frequencies) nearer to 1");
}

// The structural modes of positive frequency with their eigenvector columns, sorted by frequency.
std::vector<std::pair<AeroelasticMode, int>> structural_modes(const Eigensystem& eigen,
                                                              const FlowConditions& flow) {
  std::vector<std::pair<AeroelasticMode, int>> modes;
  for (int k = 0; k < eigen.eigenvalues.size(); ++k) {
    if (eigen.structural[k] && eigen.eigenvalues[k].imag() > 0.0) {
      modes.emplace_back(mode_of(eigen.eigenvalues[k], eigen.share[k], flow), k);
      require_finite(modes.back().first);
    }
  }
  std::sort(modes.begin(), modes.end(), [](const auto& a, const auto& b) {
    return a.first.frequency_hz < b.first.frequency_hz;
  });
  return modes;
}

std::vector<int> all_ibpas(int blades) {
  std::vector<int> ibpas(blades);
  std::iota(ibpas.begin(), ibpas.end(), 0);
  return ibpas;
}

// The initial state of the waves of `system` (theory.md (5.10): steady lag states).
VectorXcd initial_state(const AeroelasticSystem& system, const AeroStateSpace& aero,
                        const InitialConditions& initial, const FlowConditions& flow) {
  const int blades = aero.blades;
  const EngineUnits units(flow);
  const std::vector<const std::vector<double>*> fields = {&initial.h, &initial.alpha,
                                                          &initial.h_dot, &initial.alpha_dot};
  const double scales[] = {1.0 / units.length, 1.0, 1.0 / units.velocity, 1.0 / units.rate};
  VectorXcd z = VectorXcd::Zero(system.size);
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
        z[o + 4 + i - aero.first_channel[l]] = over_rate(z[o + 1], aero.channels[i].decay_rate);
      }
    }
  }
  return z;
}

}  // namespace

std::vector<IbpaModes> tuned_rotor_modes(const BladeProperties& blade, const FlowConditions& flow,
                                         const RotorAeroModel& model, bool coupling,
                                         const InterbladeCoupling& interblade) {
  const detail::RotorStructure structure(std::vector<BladeProperties>(model.blades(), blade), flow,
                                         model.blades(), interblade);
  const AeroStateSpace aero = realise(model, coupling, model.blades());
  const Eigen::Vector2d scale = detail::strain_scale({blade}, flow.chord);
  std::vector<IbpaModes> result;
  for (int l = 0; l < model.blades(); ++l) {
    const AeroelasticSystem system = assemble(structure, aero, {l});
    const Eigensystem eigen = solve(system);
    IbpaModes wave{model.ibpas[l].ibpa, {}};
    for (auto [mode, k] : structural_modes(eigen, flow)) {
      mode.bending_share =
          detail::bending_share(detail::strain_motion(system, eigen.eigenvectors.col(k), scale));
      wave.modes.push_back(mode);
    }
    result.push_back(std::move(wave));
  }
  return result;
}

std::vector<RotorMode> rotor_mode_shapes(const std::vector<BladeProperties>& blades,
                                         const FlowConditions& flow, const RotorAeroModel& model,
                                         bool coupling, const InterbladeCoupling& interblade) {
  const detail::RotorStructure structure(blades, flow, model.blades(), interblade);
  const AeroStateSpace aero = realise(model, coupling, model.blades());
  const AeroelasticSystem system = assemble(structure, aero, all_ibpas(model.blades()));
  const Eigensystem eigen = solve(system);
  const Eigen::Vector2d scale = detail::strain_scale(blades, flow.chord);
  std::vector<RotorMode> modes;
  for (const auto& [mode, k] : structural_modes(eigen, flow)) {
    modes.push_back(detail::rotor_mode(system, eigen.eigenvectors.col(k), mode, scale));
  }
  return modes;
}

std::vector<AeroelasticMode> rotor_modes(const std::vector<BladeProperties>& blades,
                                         const FlowConditions& flow, const RotorAeroModel& model,
                                         bool coupling, const InterbladeCoupling& interblade) {
  std::vector<AeroelasticMode> modes;
  for (const RotorMode& shape : rotor_mode_shapes(blades, flow, model, coupling, interblade)) {
    modes.push_back(shape.mode);
  }
  return modes;
}

std::vector<BladeDecayTimes> eigen_decay_times(const std::vector<BladeProperties>& blades,
                                               const FlowConditions& flow,
                                               const RotorAeroModel& model,
                                               const InitialConditions& initial, bool coupling,
                                               const InterbladeCoupling& interblade) {
  const int b = model.blades();
  const detail::RotorStructure structure(blades, flow, b, interblade);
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
