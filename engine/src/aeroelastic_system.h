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

// Every eigenvalue and eigenvector of the dense system (cost O(size^3)). The 4 W eigenvalues of
// largest structural share are the blade modes, the others the roots of the lag states.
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
