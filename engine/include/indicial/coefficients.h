// Unsteady aerodynamic coefficients of a flat-plate cascade in incompressible flow.
//
// The bound vorticity of the reference blade is a Glauert series with the leading-edge
// singularity and the Kutta condition built in, x = (1 - cos theta)/2:
//   gamma(theta) = 2 [a_0 cot(theta/2) + sum_{n>=1} a_n sin(n theta)],
// and the flow tangency condition is projected onto cos(m theta), m < N (Galerkin). The blade's
// own kernel and own wake are integrated analytically, the other blades through a closed-form
// blade sum.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "indicial/abandon.h"
#include "indicial/cascade.h"

namespace indicial {

// The four coefficients of L = rho U c C_Lh hdot + rho U^2 c C_La alpha and
// M = rho U c^2 C_Mh hdot + rho U^2 c^2 C_Ma alpha.
struct UnsteadyCoefficients {
  std::complex<double> lift_h;        // C_Lh, lift due to bending velocity
  std::complex<double> lift_alpha;    // C_La, lift due to pitch
  std::complex<double> moment_h;      // C_Mh, moment about the elastic axis due to bending velocity
  std::complex<double> moment_alpha;  // C_Ma, moment due to pitch
};

// L = rho U c C_Lw W and M = rho U c^2 C_Mw W of a vortical gust convected with the stream whose
// own upwash at blade m is W exp(j (k s + m beta - k x)), x from that blade's leading edge.
struct GustCoefficients {
  std::complex<double> lift;    // C_Lw
  std::complex<double> moment;  // C_Mw, about the elastic axis, nose down positive
};

// The pressure amplitude P of one acoustic mode far from the row, p = P exp(j (k s + gamma X +
// sigma_r Y)) (X normal to the row downstream, Y along it through the leading edges), per unit
// input and normalised like the coefficients: p = rho U P hdot, rho U^2 P alpha, rho U P W.
struct ModePressure {
  std::complex<double> bending;  // per unit bending velocity hdot
  std::complex<double> pitch;    // per unit pitch alpha
  std::complex<double> gust;     // per unit gust upwash W
};

// An acoustic mode that propagates (is cut on) at the row's phase angle and frequency.
struct RadiatedMode {
  int order = 0;                            // r: sigma_r = (beta + 2 pi r)/s, beta in (-pi, pi]
  double circumferential_wavenumber = 0.0;  // sigma_r [1/chord]
  double upstream_wavenumber = 0.0;         // gamma of the wave ahead of the row [1/chord]
  double downstream_wavenumber = 0.0;       // gamma of the wave behind the row [1/chord]
  ModePressure upstream;
  ModePressure downstream;
};

struct CoefficientOptions {
  // Galerkin terms N (4..kMaxGalerkinTerms). Absent: chosen from the geometry and then raised
  // by half until the accuracy estimate meets `tolerance`.
  std::optional<int> terms;
  // The relative accuracy the automatic choice of N aims at (see CoefficientSummary).
  double tolerance = 1e-10;
  // Also the gust coefficients and the radiated acoustic modes of every row.
  bool gust = false;
  // Polled before every solver set-up and every row; true stops the table (ComputationAbandoned).
  AbandonCheck abandon = {};
};

// How a table was computed.
struct CoefficientSummary {
  int terms = 0;  // Galerkin terms N of every row
  // The largest change of the four coefficients, relative to the largest of them, when N grows
  // to 1.5 N at |k| = 0, max|k|/2 and max|k|, at the hardest of the table's phase angles (the
  // one whose Glauert series has the largest relative tail): the estimated relative error.
  double accuracy_estimate = 0.0;
  bool meets_tolerance = true;  // accuracy_estimate <= CoefficientOptions::tolerance
  int solvers = 0;              // bound-vorticity systems set up (the accuracy check's included)
  // Kernel evaluations of those set-ups: the work, bounded inside the validity envelope.
  std::int64_t kernel_evaluations = 0;
};

// The work one solver set-up needs, known before it starts.
struct SolverWork {
  int terms = 0;            // Galerkin terms N
  int field_points = 0;     // collocation points 2 N + 16
  int wake_nodes = 0;       // quadrature nodes on the other blades' near wakes
  int far_field_terms = 0;  // exponentials of the wakes' far field
  std::int64_t kernel_evaluations = 0;
};

class OwnWake;

// The solver of one cascade at one interblade phase angle; its setup is shared by all k.
class CoefficientSolver {
 public:
  // Throws InputError for a cascade or frequency outside the validity envelope, and
  // std::invalid_argument for a cascade with mach > 0 (this is the incompressible solver).
  CoefficientSolver(const Cascade& cascade, double ibpa, double max_reduced_frequency,
                    const CoefficientOptions& options = {});
  ~CoefficientSolver();
  CoefficientSolver(CoefficientSolver&&) noexcept;
  CoefficientSolver& operator=(CoefficientSolver&&) noexcept;

  // The coefficients at reduced frequency k (Re k >= 0; complex k continues analytically).
  UnsteadyCoefficients at(std::complex<double> k) const;
  // The gust coefficients at real k >= 0.
  GustCoefficients gust(double k) const;

  int terms() const;
  const SolverWork& work() const;

  // The Galerkin field points x_a (midpoints in theta) used with `terms` terms.
  static std::vector<double> field_points(int terms);
  // The own wake's near-field length L [chords], shared with the far-field split.
  static constexpr double kNearWakeLength = 2.0;

 private:
  friend class SharedWakeSolvers;
  // `own_wake` is shared between solvers of equal `terms` (it depends on k only).
  CoefficientSolver(const Cascade& cascade, double ibpa, int terms, double max_reduced_frequency,
                    std::shared_ptr<const OwnWake> own_wake);
  // The Glauert coefficients a_n of the bending (h) and pitching (alpha) solutions.
  struct GlauertCoefficients {
    Eigen::VectorXcd bending;
    Eigen::VectorXcd pitching;
  };
  // The Glauert coefficients at k, given own_wake_projection(k) computed once for many solvers.
  GlauertCoefficients glauert_coefficients(std::complex<double> k,
                                           const Eigen::VectorXcd& own_wake_projection) const;
  // The Glauert coefficients of the gust's solution at k >= 0.
  Eigen::VectorXcd gust_glauert_coefficients(double k,
                                             const Eigen::VectorXcd& own_wake_projection) const;
  // The lift and moment of the Glauert coefficients at k.
  UnsteadyCoefficients loads(std::complex<double> k, const GlauertCoefficients& solution) const;
  // L = int dp and M = int dp (x - x_ea) of one solution at k, dp = gamma + j k int_0^x gamma.
  std::complex<double> lift(std::complex<double> k, const Eigen::VectorXcd& a) const;
  std::complex<double> moment(std::complex<double> k, const Eigen::VectorXcd& a) const;
  // Galerkin projection of the own wake's downwash j k W(x) / (2 pi) at k.
  Eigen::VectorXcd own_wake_projection(std::complex<double> k) const;

  struct Setup;
  std::unique_ptr<Setup> setup_;
};

struct CoefficientRow {
  double ibpa;               // [rad]
  double reduced_frequency;  // k = omega c / U
  UnsteadyCoefficients coefficients;
  std::optional<GustCoefficients> gust;      // when CoefficientOptions::gust
  std::vector<RadiatedMode> acoustic_modes;  // when CoefficientOptions::gust; none at M = 0
};

struct CoefficientTable {
  std::vector<CoefficientRow> rows;
  CoefficientSummary summary;
};

// Every (IBPA, k) pair, IBPA-major. Negative k from C(k, beta) = conj(C(-k, -beta)).
// Throws InputError (naming the field) for a cascade, phase angle or frequency outside the
// validity envelope of coefficient_envelope.h, before any work.
CoefficientTable coefficient_table(const Cascade& cascade, const std::vector<double>& ibpas,
                                   const std::vector<double>& reduced_frequencies,
                                   const CoefficientOptions& options = {});

// One coefficient set at any real k (negative k through the symmetry).
UnsteadyCoefficients cascade_coefficients(const Cascade& cascade, double ibpa,
                                          double reduced_frequency,
                                          const CoefficientOptions& options = {});

}  // namespace indicial
