// Time marching of a mistuned rotor: the 2-DOF equations of every blade with the aerodynamic
// forces of the rotor model, in engine time s = t U / c.
//
// The equations are marched in traveling-wave (IBPA) coordinates X_l, l = 0..B/2 (the waves
// l and B - l of real motion are complex conjugates, so only the half spectrum is kept):
//   (M_mean - A_l) X_l'' + FFT_l(dM x'') = F_l(X_l, X_l', y_l) + E_l - K_mean X_l - FFT_l(dK x),
// with A_l the aerodynamic added mass, F_l the quasi-steady and lag forces, E_l the external
// forcing and dK, dM each blade's deviation from the mean stiffness and mass (mistuning). The
// coupling between blades (interblade_coupling.h) adds -K_c x - C_c x': per wave its circulant
// eigenvalues when uniform, in blade space through the transforms when mistuned. Friction dampers
// (friction_damper.h) are nonlinear: their force is evaluated in blade space from the stage's
// displacements with the sliders held, and transformed to the waves; the return map moves the
// sliders once per internal step. The
// effective mass on the left is constant: it is inverted once (per IBPA when the blade masses
// are equal, as one dense operator otherwise), so mass mistuning of any size is exact.
//
// Integrator: exponential fourth-order Runge-Kutta (ETDRK4): classical RK4 for the blade states,
// the lag states' decay y' = -mu y integrated exactly, so that no decay rate limits the step.
// Step control: each requested step is cut into the fewest equal substeps that resolve the
// fastest rate of the model, friction contacts stuck (about 21 substeps per period); the record
// holds the requested steps only, so it does not depend on how often output is taken.
//
// Start of motion: the flow is steady around the blades held at their initial displacements,
// so at s = 0 the bending lag states are 0 and the pitching ones at their steady values
// y = alpha0 / mu. The initial velocities are imparted impulsively at s = 0: the lag states
// are continuous through the impulse, and the forces at s = 0+ (the first output sample) carry
// the jump of the velocity terms.
//
// Convolution::direct evaluates each lag term as the convolution integral of its exponential
// kernel with the sampled input (h' or alpha), re-summed over the stored history every internal
// step (exact exponential weights for piecewise-linear input, second order in the step); the
// history before s = 0 is the steady state. Convolution::recursive marches the lag states
// (fourth order).
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <optional>
#include <vector>

#include "indicial/aero_model.h"
#include "indicial/friction_damper.h"
#include "indicial/interblade_coupling.h"
#include "indicial/structure.h"

namespace indicial {

struct MarchOptions {
  enum class Convolution { recursive, direct };

  // Requested steps over [0, end_time]: the output grid (every output_every-th of them is
  // recorded). The integrator may take several equal substeps per requested step.
  int steps = 1000;
  double end_time = 0.03;  // [s]
  // C_La and C_Mh on; off drops lift due to pitch and moment due to bending.
  bool coupling = true;
  Convolution convolution = Convolution::recursive;
  // Direct only: the history summed, in requested steps; the whole history when empty.
  std::optional<int> history_steps;
  int output_every = 1;  // record every n-th requested step (the last one is always recorded)
  // The most internal steps (requested steps x substeps) the march may take; more throws
  // InputError naming "time/end" (or "time/steps" when no substeps are needed).
  long max_internal_steps = 100'000'000;
};

// Per-blade initial state; an empty vector means zeros, otherwise exactly B entries.
struct InitialConditions {
  std::vector<double> h;          // [m]
  std::vector<double> alpha;      // [rad]
  std::vector<double> h_dot;      // [m/s]
  std::vector<double> alpha_dot;  // [rad/s]
};

// The force on blade n is amplitude * cos(2 pi f t - 2 pi EO n / B): blade n lags blade 0 by
// 2 pi EO n / B, i.e. the traveling wave of interblade phase angle beta = -2 pi EO / B.
struct EngineOrderForcing {
  int engine_order = 1;
  double frequency_hz = 0.0;
  double lift_amplitude = 0.0;    // [N/m]
  double moment_amplitude = 0.0;  // [N]
};

// One row per output sample, one column per blade (sample-major).
using BladeSeries = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The recorded histories.
struct MarchHistories {
  std::vector<double> t;  // output times [s]
  BladeSeries h;          // [m]
  BladeSeries alpha;      // [rad]
  BladeSeries lift;       // aerodynamic lift, added mass included [N/m]
  BladeSeries moment;     // aerodynamic moment about the elastic axis [N]
  // With friction dampers only (empty otherwise): the friction force and moment on every blade.
  BladeSeries friction_lift;    // [N/m]
  BladeSeries friction_moment;  // [N]

  // One blade's history of a series, as a vector.
  static std::vector<double> of_blade(const BladeSeries& series, int blade);
};

// How the march went.
struct MarchSummary {
  double march_seconds = 0.0;  // wall-clock time of the step loop
  int steps = 0;               // requested steps taken (fewer than requested when cancelled)
  int substeps = 1;            // internal steps per requested step
  long internal_steps = 0;     // internal steps taken: steps x substeps
  bool cancelled = false;
};

// What the friction dampers did over the march, per blade; taken at every internal step, so it
// does not depend on output_every.
struct FrictionSummary {
  std::vector<double> dissipated_energy;  // work of the slip forces [J/m]
  // The limit-cycle amplitude: peak |h| and |alpha| over the last amplitude_window of the run.
  std::vector<double> peak_h;      // [m]
  std::vector<double> peak_alpha;  // [rad]
};

struct MarchResult {
  MarchHistories histories;
  MarchSummary summary;
  std::optional<FrictionSummary> friction;  // with friction dampers only
};

// Called with the fraction done (0..1) about every 1% of the steps and at most every ~1 ms of
// work; returning false cancels the march.
using ProgressCallback = std::function<bool(double progress)>;

// The internal steps (requested steps x substeps) of the march of `options`; without a model (its
// fit not yet known) only the forcing frequency sets the substeps, a lower bound. Throws
// InputError naming "time/steps" or "time/end" when over options.max_internal_steps.
long march_internal_steps(const std::vector<BladeProperties>& blades, const FlowConditions& flow,
                          const RotorAeroModel* model, const MarchOptions& options,
                          const std::optional<EngineOrderForcing>& forcing = std::nullopt,
                          const InterbladeCoupling& interblade = {},
                          const FrictionDampers& friction = {});

// Throws std::invalid_argument for inconsistent input (sizes, non-positive properties, fits), and
// InputError naming the field to blame when the march would exceed max_internal_steps or a
// recorded value would not be finite.
MarchResult march(const std::vector<BladeProperties>& blades, const FlowConditions& flow,
                  const RotorAeroModel& model, const InitialConditions& initial,
                  const MarchOptions& options,
                  const std::optional<EngineOrderForcing>& forcing = std::nullopt,
                  const ProgressCallback& progress = nullptr,
                  const InterbladeCoupling& interblade = {}, const FrictionDampers& friction = {});

}  // namespace indicial
