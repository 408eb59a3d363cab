// Unsteady aerodynamic coefficients of a flat-plate cascade in incompressible flow (SPEC 3).
//
// The bound vorticity of the reference blade is a Glauert series with the leading-edge
// singularity and the Kutta condition built in, x = (1 - cos theta)/2:
//   gamma(theta) = 2 [a_0 cot(theta/2) + sum_{n>=1} a_n sin(n theta)],
// and the flow tangency condition is projected onto cos(m theta), m < N (Galerkin). The blade's
// own kernel and own wake are integrated analytically, the other blades through CascadeKernel.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <memory>
#include <vector>

#include "indicial/cascade.h"

namespace indicial {

// The four coefficients of L = rho U c C_Lh hdot + rho U^2 c C_La alpha and
// M = rho U c^2 C_Mh hdot + rho U^2 c^2 C_Ma alpha (SPEC section 2).
struct UnsteadyCoefficients {
  std::complex<double> lift_h;        // C_Lh, lift due to bending velocity
  std::complex<double> lift_alpha;    // C_La, lift due to pitch
  std::complex<double> moment_h;      // C_Mh, moment about the elastic axis due to bending velocity
  std::complex<double> moment_alpha;  // C_Ma, moment due to pitch
};

// Galerkin terms that give at least 8 significant digits for |k| <= 10 in this geometry.
int default_galerkin_terms(const Cascade& cascade);

class OwnWake;

// The solver of one cascade at one interblade phase angle; its setup is shared by all k.
class CoefficientSolver {
 public:
  // `own_wake` may be shared between solvers of equal `terms` (it depends on k only).
  CoefficientSolver(const Cascade& cascade, double ibpa, int terms, double max_reduced_frequency,
                    std::shared_ptr<const OwnWake> own_wake = nullptr);
  ~CoefficientSolver();
  CoefficientSolver(CoefficientSolver&&) noexcept;
  CoefficientSolver& operator=(CoefficientSolver&&) noexcept;

  // The coefficients at reduced frequency k (Re k >= 0; complex k continues analytically).
  UnsteadyCoefficients at(std::complex<double> k) const;
  // The same, given own_wake_projection(k) computed once for many solvers.
  UnsteadyCoefficients at(std::complex<double> k,
                          const Eigen::VectorXcd& own_wake_projection) const;
  // Galerkin projection of the own wake's downwash j k W(x) / (2 pi) at k.
  Eigen::VectorXcd own_wake_projection(std::complex<double> k) const;

  // The Galerkin field points x_a (midpoints in theta) used with `terms` terms.
  static std::vector<double> field_points(int terms);
  // The own wake's near-field length L [chords], shared with the far-field split.
  static constexpr double kNearWakeLength = 2.0;

 private:
  struct Setup;
  std::unique_ptr<Setup> setup_;
};

struct CoefficientRow {
  double ibpa;               // [rad]
  double reduced_frequency;  // k = omega c / U
  UnsteadyCoefficients coefficients;
};

// Every (IBPA, k) pair, IBPA-major. Negative k from C(k, beta) = conj(C(-k, -beta)).
// terms <= 0 selects default_galerkin_terms(cascade).
std::vector<CoefficientRow> coefficient_table(const Cascade& cascade,
                                              const std::vector<double>& ibpas,
                                              const std::vector<double>& reduced_frequencies,
                                              int terms);

// One coefficient set at any real k (negative k through the symmetry).
UnsteadyCoefficients cascade_coefficients(const Cascade& cascade, double ibpa,
                                          double reduced_frequency, int terms);

}  // namespace indicial
