// Time marching of a mistuned rotor (SPEC section 6): the 2-DOF equations of every blade with
// the aerodynamic forces of the rotor model, classical RK4 in engine time s = t U / c.
//
// The equations are marched in traveling-wave (IBPA) coordinates X_l, l = 0..B/2 (the waves
// l and B - l of real motion are complex conjugates, so only the half spectrum is kept):
//   (M_mean - A_l) X_l'' = F_l(X_l, X_l', y_l) + E_l - K_mean X_l - FFT_l(dK x + dM x''),
// with A_l the aerodynamic added mass, F_l the quasi-steady and lag forces, E_l the external
// forcing and dK, dM each blade's deviation from the mean stiffness and mass (mistuning).
// Lag states y live per IBPA (complex). When the blades' mass matrices are equal the
// acceleration comes from one 2x2 solve per IBPA; otherwise from a fixed-point iteration
// preconditioned by that tuned system, converged to round-off (its count is reported).
// Per step the cost is O(B log B) (O(B^2) DFT for B <= 16).
//
// Start of motion: the flow is steady around the blades held at their initial displacements,
// so at s = 0 the bending lag states are 0 and the pitching ones at their steady values
// y = alpha0 / mu. The initial velocities are imparted impulsively at s = 0: the lag states
// are continuous through the impulse, and the forces at s = 0+ (the first output sample) carry
// the jump of the velocity terms.
//
// Convolution::direct evaluates each lag term as the convolution integral of its exponential
// kernel with the sampled input (h' or alpha), re-summed over the stored history every step
// (exact exponential weights for piecewise-linear input, second order in the time step); the
// history before s = 0 is the steady state. Convolution::recursive marches the lag states in
// the RK4 stages (fourth order).
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "indicial/aero_model.h"
#include "indicial/structure.h"

namespace indicial {

struct MarchSettings {
  enum class Convolution { recursive, direct };

  int steps = 1000;        // RK4 steps over [0, end_time]
  double end_time = 0.03;  // [s]
  bool coupling = true;  // C_La and C_Mh on; off drops lift due to pitch and moment due to bending
  Convolution convolution = Convolution::recursive;
  std::optional<int> history_steps;  // direct only: steps of history summed; unbounded if empty
  int output_every = 1;              // record every n-th step (the last step is always recorded)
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

struct BladeHistory {
  std::vector<double> h;       // [m]
  std::vector<double> alpha;   // [rad]
  std::vector<double> lift;    // aerodynamic lift, added mass included [N/m]
  std::vector<double> moment;  // aerodynamic moment about the elastic axis [N]
};

struct MarchResult {
  std::vector<double> t;  // output times [s]
  std::vector<BladeHistory> blades;
  double march_seconds = 0.0;  // wall-clock time of the step loop
  int steps = 0;               // steps taken (fewer than requested when cancelled)
  bool cancelled = false;
  int mass_iterations_max = 0;  // fixed-point iterations per stage (0: tuned mass, direct)
  double mass_iterations_mean = 0.0;
};

// Called with the fraction done (0..1) about every 1% of the steps and at most every ~1 ms of
// work; returning false cancels the march.
using ProgressCallback = std::function<bool(double progress)>;

// Throws std::invalid_argument for inconsistent input (sizes, non-positive properties, fits).
MarchResult march(const std::vector<BladeProperties>& blades, const FlowConditions& flow,
                  const RotorAeroModel& model, const InitialConditions& initial,
                  const MarchSettings& settings,
                  const std::optional<EngineOrderForcing>& forcing = std::nullopt,
                  const ProgressCallback& progress = nullptr);

}  // namespace indicial
