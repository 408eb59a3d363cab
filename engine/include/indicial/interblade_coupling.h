// Structural coupling between the blades of a rotor (theory.md (5.17)-(5.20)): a part-span shroud
// or the disk ties neighbouring blades together. Springs and dampers join blade n to blade n + 1
// (mod B, interface n) in bending and in torsion, each given per interface so that the coupling
// may itself be mistuned, or the whole blade-space stiffness matrix is given. Per unit span, SI:
//   forces on the blades = -K_c x - C_c x',  x = [h_0..h_{B-1}, alpha_0..alpha_{B-1}].
// A spring k between blades n and n + 1 adds k to K_c(n, n) and K_c(n+1, n+1) and -k to
// K_c(n, n+1) and K_c(n+1, n); equal springs on every interface make K_c circulant, with the
// eigenvalue 2 k (1 - cos beta) on the traveling wave of interblade phase angle beta.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "indicial/structure.h"

namespace indicial {

struct InterbladeCoupling {
  // Per interface n = 0..B-1 (blades n and n + 1 mod B), or one value for every interface; empty
  // means none. All >= 0.
  std::vector<double> bending_stiffness;  // [N/m^2]
  std::vector<double> torsion_stiffness;  // [N]
  std::vector<double> bending_damping;    // [N s/m^2]
  std::vector<double> torsion_damping;    // [N s]
  // Instead of the stiffness springs: K_c itself, 2B x 2B over [h_0..h_{B-1}, alpha_0..], rows
  // and columns in N/m^2 (h, h), N/m (h, alpha and alpha, h) and N (alpha, alpha); symmetric and
  // positive semi-definite. Empty when the springs are given.
  Eigen::MatrixXd stiffness_matrix;

  bool none() const;
};

// K_c and C_c of a rotor of `blades` blades, SI, over [h_0..h_{B-1}, alpha_0..alpha_{B-1}];
// `uniform` when they are circulant with no bending-torsion terms (equal springs on every
// interface), so that every traveling wave moves on its own. Throws InputError naming the field
// ("coupling/bending_stiffness", ..., "coupling/stiffness_matrix") for a wrong length, a negative
// or non-finite value, or a matrix of the wrong size, not symmetric or not positive semi-definite.
struct CouplingMatrices {
  Eigen::MatrixXd stiffness;
  Eigen::MatrixXd damping;
  bool uniform = true;
};
CouplingMatrices blade_space_coupling(const InterbladeCoupling& coupling, int blades);

// The matrices of blade_space_coupling in engine units (the scaling of each blade's stiffness,
// engine_matrices; the damping with time s = t U / c), for states [H_n = h_n / c, A_n].
CouplingMatrices engine_coupling(const InterbladeCoupling& coupling, int blades,
                                 const FlowConditions& flow);

}  // namespace indicial
