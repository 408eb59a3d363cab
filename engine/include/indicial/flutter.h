// Flutter and divergence of a tuned rotor over a range of flow velocities (docs/flutter.md).
//
// At each velocity U the structural modes of every traveling wave are the eigenvalues of the same
// fitted model as the stability analysis (velocity enters through the engine-unit structure,
// stiffness over rho U^2). Each wave's modes are followed from one velocity to the next by their
// blade motion (h, alpha), so a curve is one physical mode even where frequencies cross.
//   flutter:    the least velocity where a curve's damping ratio falls through zero, refined by
//               bracketing root-finding on that curve's damping;
//   divergence: the least velocity where a real (zero-frequency) eigenvalue of a real wave
//               (beta = 0 or pi) passes through zero to Re > 0, refined by bisection on the sign of
//               the wave's determinant.
// At the flutter point the eigenvalue is purely imaginary, so the frequency-domain flutter
// matrix of the coefficient solver (no fit) at the real reduced frequency k = omega c / U must be
// singular to within the fit's error: FlutterDeterminantCheck says how nearly it is.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "indicial/aero_model.h"
#include "indicial/cascade.h"
#include "indicial/coefficients.h"
#include "indicial/structure.h"

namespace indicial {

struct FlutterOptions {
  std::vector<double> velocities;    // U [m/s] of the sweep: positive, finite, strictly ascending
  double density = 0.0;              // rho [kg/m^3]
  double chord = 0.0;                // c [m]
  bool coupling = true;              // lift and moment couple h and alpha (C_La, C_Mh)
  double fit_k_max = 0.0;            // the fit's reduced-frequency range [0, k_max]; 0: unknown
  double damping_tolerance = 1e-9;   // refinement stops when |damping ratio| <= this ...
  double velocity_tolerance = 1e-8;  // ... or the bracket is narrower than this times U
  int max_refinement_iterations = 200;
};

// One structural mode of one traveling wave followed through the sweep. Entries are empty at
// velocities where the mode has no positive frequency (it has become static).
struct FlutterCurve {
  int ibpa_index = 0;  // l
  double ibpa = 0.0;   // beta_l = 2 pi l / B [rad]
  int mode = 0;        // 0, 1: order of frequency at the first velocity
  // K_h |h|^2 / (K_h |h|^2 + K_a |alpha|^2): the share of the mode's strain energy in bending,
  // at the first velocity.
  double bending_share = 0;
  std::vector<std::optional<double>> frequency_hz;
  std::vector<std::optional<double>> damping_ratio;
  std::vector<std::optional<double>> reduced_frequency;  // omega c / U
};

// The fit-free check of a flutter point: D(p) = p^2 M + K - Q(k), p = j k, per unit of the
// engine's units, Q the coefficient solver's [[p C_Lh, C_La], [p C_Mh, C_Ma]].
struct FlutterDeterminantCheck {
  double relative_singular_value = 0;  // sigma_min / sigma_max of D at the flutter k
  // ||D_fit - D|| / sigma_max: the fit's error in D there. D_fit is singular at the flutter point,
  // so relative_singular_value cannot exceed this (Weyl's inequality).
  double fit_error_bound = 0;
  Complex eigenvalue;        // root of det D(p) = 0 nearest the flutter point [1/s]
  double damping_ratio = 0;  // of that root: the damping the fit-free equation implies
  double frequency_hz = 0;   // of that root
  int iterations = 0;        // secant steps of that root
};

struct FlutterPoint {
  double velocity = 0;           // U_f [m/s]
  Complex eigenvalue;            // of the critical mode at U_f [1/s]
  double frequency_hz = 0;       // of the critical mode at U_f
  double damping_ratio = 0;      // residual of the refinement (|.| <= damping_tolerance or tiny)
  double reduced_frequency = 0;  // omega c / U_f
  int curve = 0;                 // index into FlutterAnalysis::curves
  int ibpa_index = 0;
  double ibpa = 0;               // [rad]
  double bending_share = 0;      // of the critical mode at U_f (see FlutterCurve)
  bool within_fit_range = true;  // reduced_frequency <= fit_k_max (true when k_max unknown)
  double bracket_low = 0, bracket_high = 0;  // [m/s] the final bracket of the root
  int iterations = 0;                        // eigen-solves of the refinement
  std::optional<FlutterDeterminantCheck> determinant_check;
};

struct DivergencePoint {
  double velocity = 0;  // U_d [m/s]
  int ibpa_index = 0;
  double ibpa = 0;  // [rad]
  double bracket_low = 0, bracket_high = 0;
  int iterations = 0;
};

struct FlutterAnalysis {
  int blades = 0;                             // B
  bool mistuned = false;                      // the whole rotor was solved as one system
  std::vector<double> velocities;             // the sweep [m/s]
  std::vector<FlutterCurve> curves;           // by IBPA, then mode
  std::optional<FlutterPoint> flutter;        // empty: no crossing in the range
  std::optional<DivergencePoint> divergence;  // empty: none in the range
  std::vector<std::string> warnings;          // reduced frequencies outside the fit, etc.
  int eigen_solves = 0;                       // wave eigenproblems solved in all
};

// The fit-free flutter matrix's check at a flutter point (the coefficient solver of `cascade`
// with `options`).
struct FlutterCheckInput {
  Cascade cascade;
  CoefficientOptions options;
};

// Sweeps, tracks and refines as described above. Throws InputError (field "velocity/...")
// for a sweep that is empty, not ascending or not positive, and the engine's errors for a
// structure or flow outside the nondimensional envelope at any velocity.
FlutterAnalysis flutter_analysis(const BladeProperties& blade, const RotorAeroModel& model,
                                 const FlutterOptions& options,
                                 const std::optional<FlutterCheckInput>& check = std::nullopt);

// A mistuned rotor, one blade per phase angle of `model`: the whole rotor is one system, its
// traveling waves coupled by the mistuning, so a curve is one of the rotor's 2 B structural modes
// (mode = its order of frequency at the first velocity) and its ibpa_index (as that of the
// flutter point) names the wave carrying the largest share of the mode's strain energy.
// Divergence is found from the whole system's determinant (real for the rotor); its ibpa_index
// is 0 and means nothing. There is no fit-free check: a mistuned rotor has no single IBPA whose
// coefficients would give it. Cost: O((B (4 + lag states))^3) per velocity solved.
FlutterAnalysis mistuned_flutter_analysis(const std::vector<BladeProperties>& blades,
                                          const RotorAeroModel& model,
                                          const FlutterOptions& options);

// The check itself, at velocity U for wave `ibpa_index` whose fitted eigenvalue is
// `eigenvalue` [1/s] (near the imaginary axis).
FlutterDeterminantCheck flutter_determinant_check(const BladeProperties& blade,
                                                  const FlowConditions& flow,
                                                  const RotorAeroModel& model, int ibpa_index,
                                                  Complex eigenvalue, bool coupling,
                                                  const FlutterCheckInput& check);

}  // namespace indicial
