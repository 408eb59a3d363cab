// The rotor's aeroelastic equations in traveling-wave coordinates (docs/time_domain.md), kept in
// blocks so that both the dense eigen-solve and the shift-invert solve of a few modes use them.
// Per wave w (phase angle index ibpas[w]) the states are [H, A, H', A', lag states of w]:
//   mass [H'', A''] = stiffness_force [H, A] + damping_force [H', A'] + sum_lags gain y,
//   y' = -decay_rate y + input,  input = H' (bending lag) or A (pitching lag),
// with mass and stiffness_force dense over the waves when the rotor is mistuned, and
// damping_force too when the coupling between blades is.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <vector>

#include "indicial/aero_model.h"
#include "indicial/stability.h"
#include "rotor_structure.h"

namespace indicial::detail {

struct AeroelasticSystem {
  struct Lag {
    int state = 0;        // index in the state vector
    int force = 0;        // row of the force (2 w + lift 0 / moment 1)
    int input = 0;        // column of the input: 2 w (H, through H') or 2 w + 1 (A)
    bool bending = true;  // input H' (bending) or A (pitching)
    Complex decay_rate;   // mu or nu [U/c]
    Complex gain;
  };

  std::vector<int> ibpas;
  std::vector<int> offset;           // first state of each wave
  int size = 0;                      // number of states
  Eigen::MatrixXcd mass;             // 2W x 2W, structure minus added mass (with mistuning)
  Eigen::MatrixXcd stiffness_force;  // 2W x 2W, aerodynamic position gain minus stiffness
  Eigen::MatrixXcd damping_force;    // 2W x 2W, aerodynamic velocity gain minus coupling damping
  std::vector<Lag> lags;
  std::vector<double> scale;     // per state, to a common velocity (structural share)
  std::vector<bool> structural;  // per state: H, A, H', A'
  // The same three matrices of the structure alone (no added mass, gains or lags): its
  // eigenvalues, in vacuum, tell the blade modes from the lag roots.
  Eigen::MatrixXcd structure_mass, structure_stiffness_force, structure_damping_force;

  int waves() const { return static_cast<int>(ibpas.size()); }
};

// The waves `ibpas` of the rotor; the mistuning couples them (all waves are needed for it to be
// exact; a single wave with mistuning = false is the mean blade's tuned system of that wave).
AeroelasticSystem assemble(const RotorStructure& structure, const AeroStateSpace& aero,
                           const std::vector<int>& ibpas, bool mistuning = true);

// The system at the Laplace variable sigma (engine units) with the velocity and lag states
// eliminated, y = input / (mu + sigma): the 2W x 2W matrix R with
//   R(sigma) X = -F  for  mass X'' = stiffness_force X + damping_force X' + sum gain y + F,
//   R = stiffness_force + sigma damping_force - sigma^2 mass + sum gain phi e_force e_input^T,
// phi = sigma / (mu + sigma) for a bending lag (input H'), 1 / (mu + sigma) for a pitching one.
Eigen::MatrixXcd reduced_dynamics(const AeroelasticSystem& system, Complex sigma);

// z' = A z, dense (size x size).
Eigen::MatrixXcd state_matrix(const AeroelasticSystem& system);

// The share of an eigenvector in the blade states, with the states scaled to a common velocity.
double structural_share(const AeroelasticSystem& system, const Eigen::VectorXcd& eigenvector);

// The share in the blade states below which an eigenvector is a root of the lag states, not a
// blade mode. Blade modes need not be blade-dominated: a 24-blade mistuned rotor on fitted
// cascade aerodynamics has blade modes of share 0.42 and lag roots of share below 0.01.
inline constexpr double kBladeModeShare = 0.1;

// Every eigenvalue and eigenvector of the dense system (cost O(size^3)), and which 4 W of them are
// the blade modes, the others being roots of the lag states. With real lags only (their roots
// are real), the blade modes are those of largest structural share. With damped-harmonic lags
// the share does not tell: the structure on the stiffness of many lags has fast modes (1 kHz
// against blade modes near 100 Hz; or at 160 Hz with damping ratio 0.9) of share 0.6-0.9 where
// the blade modes have 0.4. There each in-vacuum eigenvalue takes its nearest eigenvalue
// (relative distance) of share >= kBladeModeShare, nearest pairs first, one to one: the blade
// modes are those that continue the in-vacuum ones.
struct Eigensystem {
  Eigen::VectorXcd eigenvalues;  // engine units
  Eigen::MatrixXcd eigenvectors;
  std::vector<bool> structural;
  std::vector<double> share;
};
Eigensystem solve(const AeroelasticSystem& system);

// The mode of an eigenvalue in engine units: SI eigenvalue, frequency, damping ratio, decay time.
AeroelasticMode mode_of(Complex engine_eigenvalue, double share, const FlowConditions& flow);

}  // namespace indicial::detail
