// The structural model of one blade (theory.md (5.1), (5.2)), per unit span, SI:
//   m h_tt + m d alpha_tt + K_h h = L,
//   m d h_tt + (I_G + m d^2) alpha_tt + K_a alpha = M,
// h up, alpha nose down, d = x_cg - x_ea positive aft.
#pragma once

#include <Eigen/Dense>

namespace indicial {

struct BladeProperties {
  double mass = 0.0;               // m [kg/m]
  double inertia = 0.0;            // I_G, about the centre of gravity [kg m]
  double cg_offset = 0.0;          // d = x_cg - x_ea, positive aft [m]
  double bending_stiffness = 0.0;  // K_h [N/m^2]
  double torsion_stiffness = 0.0;  // K_a [N]

  bool operator==(const BladeProperties&) const = default;
};

struct FlowConditions {
  double density = 0.0;   // rho [kg/m^3]
  double velocity = 0.0;  // U [m/s]
  double chord = 0.0;     // c [m]
};

// The engine's units (theory.md (1.1), (1.2)): lengths in chords, time s = t U / c, the lift
// row divided by rho U^2 c and the moment row by rho U^2 c^2. Each member is the SI value of one
// engine unit: an engine quantity times it is SI, an SI quantity over it is in engine units.
// Degrees of freedom are numbered 0 (bending, h) and 1 (torsion, alpha).
struct EngineUnits {
  explicit EngineUnits(const FlowConditions& flow);

  double length = 0.0;    // c [m]: h = c H
  double velocity = 0.0;  // U [m/s]: h_dot = U H'
  double rate = 0.0;      // U / c [1/s]: d/dt = (U / c) d/ds, omega = (U / c) k
  double lift = 0.0;      // rho U^2 c [N/m]
  double moment = 0.0;    // rho U^2 c^2 [N]

  // rho U^2 c^(row + column): a stiffness between the DOFs `row` and `column` [SI].
  double stiffness(int row, int column) const;
  // rho c^(2 + row + column): a mass (or inertia) between the DOFs `row` and `column` [SI].
  double mass(int row, int column) const;
  // k = omega c / U of a frequency [Hz].
  double reduced_frequency(double frequency_hz) const;

 private:
  double density_ = 0.0;
};

// Throw std::invalid_argument naming the field that is not positive (or not finite).
void validate(const BladeProperties& blade);
void validate(const FlowConditions& flow);

// I_G + m d^2 [kg m].
double inertia_about_elastic_axis(const BladeProperties& blade);

// The in-vacuum natural frequencies, roots of det(K - omega^2 M) = 0, ascending [Hz].
struct InVacuumFrequencies {
  double first_hz = 0.0;
  double second_hz = 0.0;
};
InVacuumFrequencies in_vacuum_frequencies(const BladeProperties& blade);

// Mass and stiffness in engine units (h in chords, alpha, time s = t U / c), rows (lift, moment)
// divided by rho U^2 c and rho U^2 c^2: mass = [[m, m d/c], [m d/c, I_ea/c^2]] / (rho c^2),
// stiffness = diag(K_h / (rho U^2), K_a / (rho U^2 c^2)).
struct StructuralMatrices {
  Eigen::Matrix2d mass;
  Eigen::Matrix2d stiffness;
};
StructuralMatrices engine_matrices(const BladeProperties& blade, const FlowConditions& flow);

}  // namespace indicial
