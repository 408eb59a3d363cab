// The aerodynamic model of a rotor: one set of four fitted coefficients per interblade phase
// angle (theory.md (1.8), (3.1), (3.2)), and its time-domain state-space realisation (theory.md
// (5.4), (5.5)).
//
// Engine units: time s = t U / c, h in chords, alpha in rad, L_e = L / (rho U^2 c),
// M_e = M / (rho U^2 c^2), ' = d/ds. Per traveling wave, L_e = C_Lh h' + C_La alpha and
// M_e = C_Mh h' + C_Ma alpha.
//
// Realisation of one fit (no accelerations in the lag equations):
//   bending,  lag states y_i' = -mu_i y_i + h':
//     C_h h' -> a0 h' + sum_i a_i (h' - mu_i y_i) + a_{I+1} h''
//   pitching, lag states y_i' = -mu_i y_i + alpha:
//     C_a alpha -> a0 alpha + sum_i a_i (alpha' - mu_i alpha + mu_i^2 y_i) + a_{I+1} alpha'
//                  + a_{I+2} alpha''
// The h'' and alpha'' terms are the added mass; the solvers move them into the mass matrix.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "indicial/rational_fit.h"

namespace indicial {

// The fits of one interblade phase angle.
struct IbpaModel {
  double ibpa = 0.0;  // beta [rad]
  RationalFit lift_h, lift_alpha, moment_h, moment_alpha;
};

// A B-bladed rotor: ibpas[l].ibpa = 2 pi l / B for l = 0..B-1, and the fits at l and B - l are
// complex conjugates (same mu, conjugate a), so that every blade-space quantity is real.
struct RotorAeroModel {
  std::vector<IbpaModel> ibpas;

  int blades() const { return static_cast<int>(ibpas.size()); }
};

enum class Coefficient { lift_h, lift_alpha, moment_h, moment_alpha };

const RationalFit& fit_of(const IbpaModel& model, Coefficient coefficient);

// Throws std::invalid_argument naming the first inconsistency: phase angles not 2 pi l / B,
// wrong form or number of coefficients, a non-positive decay rate, fits at l and B - l not
// conjugate (relative tolerance 1e-10).
void validate(const RotorAeroModel& model);

// One exponential lag term of the realisation: y' = -decay_rate y + input, force += gain y.
// The input is h' for a bending coefficient and alpha for a pitching one. The decay rate is
// complex (Re > 0) for a damped-harmonic term nu: then y is a damped oscillation.
struct LagChannel {
  int ibpa = 0;        // index l of the phase angle
  int force = 0;       // 0 lift, 1 moment
  int dof = 0;         // 0 bending (input h'), 1 pitching (input alpha)
  Complex decay_rate;  // mu or nu [U/c]
  Complex gain;        // -a_i mu_i (bending) or a_i mu_i^2 (pitching)
};

// x / rate, by real division when the rate is real (so real lags keep their exact arithmetic).
inline Complex over_rate(Complex x, Complex rate) {
  return rate.imag() == 0.0 ? x / rate.real() : x / rate;
}

// The realisation of a rotor model for the phase angles l = 0..ibpa_count-1. Per IBPA the force
// (lift, moment) is position_gain * (h, alpha) + velocity_gain * (h', alpha')
// + added_mass * (h'', alpha'') + sum of the lag channels of that IBPA.
struct AeroStateSpace {
  int blades = 0;
  int ibpa_count = 0;
  std::vector<Eigen::Matrix2cd> position_gain, velocity_gain, added_mass;  // [l](force, dof)
  std::vector<LagChannel> channels;                                        // grouped by l

  // The channels of phase angle l are channels[first_channel[l] .. first_channel[l + 1]).
  std::vector<int> first_channel;
};

// coupling = false drops C_La and C_Mh (lift due to pitch, moment due to bending) entirely.
// ibpa_count = B / 2 + 1 gives the half spectrum used by the marcher (l and B - l conjugate).
AeroStateSpace realise(const RotorAeroModel& model, bool coupling, int ibpa_count);

}  // namespace indicial
