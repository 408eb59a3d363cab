#include "march_step_control.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "indicial/cascade.h"
#include "indicial/input_error.h"

namespace indicial::detail {
namespace {

// The larger eigenvalue magnitude of a complex 2x2 matrix (roots of its characteristic
// polynomial lambda^2 - tr lambda + det).
double spectral_radius(const Eigen::Matrix2cd& m) {
  const Complex trace = m.trace(), det = m.determinant();
  const Complex root = std::sqrt(trace * trace - 4.0 * det);
  return std::max(std::abs(0.5 * (trace + root)), std::abs(0.5 * (trace - root)));
}

// Per DOF (0 bending, 1 torsion) a bound on the eigenvalues of a coupling matrix over
// [H_0.., A_0..]: its largest absolute row sum over that DOF's rows (Gershgorin).
Eigen::Matrix2d coupling_bound(const Eigen::MatrixXd& coupling) {
  const Eigen::Index blades = coupling.rows() / 2;
  const Eigen::VectorXd rows = coupling.cwiseAbs().rowwise().sum();
  Eigen::Matrix2d bound = Eigen::Matrix2d::Zero();
  for (int d = 0; d < 2; ++d) bound(d, d) = rows.segment(d * blades, blades).maxCoeff();
  return bound;
}

}  // namespace

double fastest_rate(const RotorStructure& structure, const AeroStateSpace& aero,
                    const Eigen::MatrixXd& contact_stiffness) {
  double fastest = 0.0;
  // The coupling between blades stiffens and damps every wave by at most these bounds.
  Eigen::Matrix2cd coupling_stiffness = Eigen::Matrix2cd::Zero();
  Eigen::Matrix2cd coupling_damping = Eigen::Matrix2cd::Zero();
  if (structure.coupled) {
    coupling_stiffness = coupling_bound(structure.coupling.stiffness).cast<Complex>();
    coupling_damping = coupling_bound(structure.coupling.damping).cast<Complex>();
  }
  if (contact_stiffness.size() > 0) {
    coupling_stiffness += coupling_bound(contact_stiffness).cast<Complex>();
  }
  for (int l = 0; l < aero.ibpa_count; ++l) {
    Eigen::Matrix2cd steady_position = aero.position_gain[l];
    Eigen::Matrix2cd steady_velocity = aero.velocity_gain[l];
    for (int k = aero.first_channel[l]; k < aero.first_channel[l + 1]; ++k) {
      const LagChannel& channel = aero.channels[k];
      auto& gains = channel.dof == 0 ? steady_velocity : steady_position;
      gains(channel.force, channel.dof) += over_rate(channel.gain, channel.decay_rate);
    }
    for (const StructuralMatrices& blade : structure.blades) {
      const Eigen::Matrix2cd inverse = (blade.mass.cast<Complex>() - aero.added_mass[l]).inverse();
      const Eigen::Matrix2cd stiffness = blade.stiffness.cast<Complex>() + coupling_stiffness;
      for (bool steady : {false, true}) {
        const auto& position = steady ? steady_position : aero.position_gain[l];
        const auto& velocity = steady ? steady_velocity : aero.velocity_gain[l];
        const double rate = spectral_radius(inverse * (velocity - coupling_damping)) +
                            std::sqrt(spectral_radius(inverse * (stiffness - position)));
        fastest = std::max(fastest, rate);
      }
    }
  }
  return fastest;
}

int substeps_per_step(double fastest_rate, double ds) {
  const double needed = std::ceil(fastest_rate * ds / kLargestPhasePerStep);
  if (!(needed < static_cast<double>(std::numeric_limits<int>::max()))) {
    return std::numeric_limits<int>::max();
  }
  return std::max(1, static_cast<int>(needed));
}

int budgeted_substeps(double fastest_rate, const FlowConditions& flow, const MarchOptions& options,
                      const std::optional<EngineOrderForcing>& forcing) {
  const EngineUnits units(flow);
  if (!std::isfinite(units.moment)) {
    throw InputError("flow/velocity", "the dynamic pressure rho U^2 is not a finite number at " +
                                          std::to_string(flow.velocity) +
                                          " m/s: lower flow/velocity");
  }
  const double ds = options.end_time / options.steps * units.rate;
  if (!std::isfinite(ds)) {
    throw InputError("time/end", "the step time.end / time.steps in engine time (t U / c) is " +
                                     std::to_string(ds) + ": shorten time/end");
  }
  double rate = fastest_rate;
  if (forcing) rate = std::max(rate, units.reduced_frequency(forcing->frequency_hz));
  const int substeps = substeps_per_step(rate, ds);
  const double internal = static_cast<double>(options.steps) * substeps;
  if (internal > static_cast<double>(options.max_internal_steps)) {
    const std::string limit = std::to_string(options.max_internal_steps);
    if (substeps == 1) {
      throw InputError("time/steps", "the march would take " + std::to_string(options.steps) +
                                         " steps, over the limit of " + limit);
    }
    throw InputError("time/end",
                     "resolving the fastest mode of the rotor or its forcing (" +
                         std::to_string(rate * units.rate / (2.0 * kPi)) + " Hz) over time/end " +
                         "needs " + std::to_string(static_cast<long long>(internal)) +
                         " internal steps, over the limit of " + limit + ": shorten time/end");
  }
  return substeps;
}

}  // namespace indicial::detail
