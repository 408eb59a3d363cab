// Unsteady coefficients of a flat-plate cascade in subsonic compressible flow (0 < M < 1).
//
// The unknown is the pressure jump, a Glauert series with the leading-edge singularity and the
// Kutta condition built in: dp dxi = sum_n a_n B_n(phi) d phi (B_0 = 1 + cos phi,
// B_n = sin(n phi) sin(phi)). The upwash it induces through the kernel of compressible_kernel.h
// equals the blade's normal velocity, projected onto cos(m theta), m < N (Galerkin): the Cauchy
// pole and the two logarithms analytically, the smooth steady part and the remainder by the
// midpoint rule in theta (Q = 2N + 16 field points) and phi (Q + 1 source points, so that no
// source point coincides with a field point).
#pragma once

#include <Eigen/Dense>
#include <cstdint>

#include "indicial/cascade.h"
#include "indicial/coefficients.h"

namespace indicial {

class CompressibleSolver {
 public:
  CompressibleSolver(const Cascade& cascade, double ibpa, int terms);

  // The coefficients at k >= 0. Throws InputError naming "reduced_frequencies" at a cut-on
  // frequency.
  UnsteadyCoefficients at(double k) const;

  // The gust coefficients (coefficients.h): the blades induce -W exp(-j k x).
  GustCoefficients gust(double k) const;

  // The coefficients, the gust's and the radiated modes at k >= 0, from one kernel.
  struct Response {
    UnsteadyCoefficients coefficients;
    GustCoefficients gust;
    std::vector<RadiatedMode> modes;
  };
  Response response(double k) const;

  int terms() const { return terms_; }
  // Mode-sum terms evaluated so far (direct modes and tail nodes, over all field-source pairs).
  std::int64_t kernel_evaluations() const { return evaluations_; }

 private:
  // The Glauert coefficients of the pressure jumps whose upwash is each column of `upwash`
  // (samples at the field points) at k.
  Eigen::MatrixXcd pressure_jumps(double k, const Eigen::MatrixXcd& upwash) const;
  // The normal velocity of the blade in bending (hdot = 1), in pitch (alpha = 1) and the
  // opposite of the gust's upwash, at the field points.
  Eigen::MatrixXcd upwash(double k, bool gust) const;
  std::complex<double> lift(const Eigen::VectorXcd& a) const;
  std::complex<double> moment(const Eigen::VectorXcd& a) const;

  Cascade cascade_;
  double ibpa_;
  int terms_;
  std::vector<double> field_;   // x_a
  std::vector<double> source_;  // xi_b
  double closest_;              // min |x_a - xi_b|
  Eigen::MatrixXd projector_;   // (pi/Q) cos(m theta_a)
  Eigen::MatrixXd basis_;       // (pi/(Q+1)) B_n(phi_b)
  Eigen::MatrixXcd steady_;     // own Cauchy pole and the steady kernel of the other blades
  Eigen::MatrixXd log_, x_log_;
  Eigen::RowVectorXd lift_, first_moment_;  // int dp dxi, int dp xi dxi per a_n
  mutable std::int64_t evaluations_ = 0;
};

// The table of coefficient_table() for a cascade with mach > 0 (same contract).
CoefficientTable compressible_coefficient_table(const Cascade& cascade,
                                                const std::vector<double>& ibpas,
                                                const std::vector<double>& reduced_frequencies,
                                                const CoefficientOptions& options);

}  // namespace indicial
