// A blade-space matrix of the coupling between blades (rows and columns [x_0..x_{B-1}] of
// bending, then of torsion) seen by the traveling waves (theory.md (5.19)): with
// x_n = sum_m X_m exp(j n beta_m) and F_l = (1/B) sum_n f_n exp(-j n beta_l),
//   K_lm = (1/B) sum_{n,p} exp(-j n beta_l) K_np exp(j p beta_m),
// as a 2W x 2W matrix over [H_w, A_w] of the waves `ibpas` (row 2 w + DOF).
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace indicial::detail {

Eigen::MatrixXcd coupling_in_waves(const Eigen::MatrixXd& blade_space,
                                   const std::vector<int>& ibpas);

}  // namespace indicial::detail
