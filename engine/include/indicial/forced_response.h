// Steady forced response of a rotor to engine-order forcing, in the frequency domain, on the same
// fitted model as the stability analysis and the march.
//
// The force on blade n is Re(F exp(j (omega t - 2 pi EO n / B))), F = (lift, moment amplitude):
// the single traveling wave l = -EO mod B. The steady motion is x_n = Re(X_n exp(j omega t)).
// With s = j k (k = omega c / U, engine units) the lag states are eliminated exactly,
// y = input / (j k + mu), which leaves per traveling wave the 2x2 dynamic stiffness
//   D(k) = -k^2 mass - stiffness_force - j k damping_force - sum_lags gain u / (j k + mu),
// u = j k for a bending lag (input h') and 1 for a pitching one (input alpha), and D X = F.
// A tuned rotor answers on the forced wave alone; a mistuned rotor couples every wave, one dense
// 2B x 2B complex solve per frequency.
//
// Peaks: per blade and DOF the largest amplitude over the swept frequencies, refined by
// golden-section search between the neighbours of the sweep's maximum (relative frequency
// tolerance peak_tolerance), so that the peak does not depend on the sweep's spacing once the
// sweep resolves the resonance. A maximum at an end of the sweep is reported there and marked.
#pragma once

#include <vector>

#include "indicial/aero_model.h"
#include "indicial/interblade_coupling.h"
#include "indicial/march.h"
#include "indicial/structure.h"

namespace indicial {

struct ForcedResponseOptions {
  std::vector<double> frequencies_hz;  // the sweep, strictly ascending, > 0 [Hz]
  bool coupling = true;                // C_La and C_Mh on
  bool refine_peaks = true;            // golden-section refinement of every peak
  double peak_tolerance = 1e-7;        // relative frequency bracket at which refinement stops
};

// One blade's steady motion: x(t) = Re(amplitude exp(j omega t)).
struct BladeHarmonic {
  Complex h;      // [m]
  Complex alpha;  // [rad]
};

// The largest steady amplitude of one DOF of one blade over the sweep.
struct AmplitudePeak {
  double amplitude = 0.0;     // |h| [m] or |alpha| [rad]
  double frequency_hz = 0.0;  // where it is reached
  bool at_sweep_end = false;  // the maximum is at the first or last frequency (not a resonance)
};

struct BladePeaks {
  AmplitudePeak h;
  AmplitudePeak alpha;
};

struct ForcedResponse {
  std::vector<double> frequencies_hz;
  std::vector<std::vector<BladeHarmonic>> harmonics;  // [frequency][blade]
  std::vector<BladePeaks> peaks;                      // [blade]
  bool mistuned = false;  // solved on all waves coupled by the mistuning
  int forced_wave = 0;    // l = -EO mod B, interblade phase angle 2 pi l / B
  long solves = 0;        // dynamic-stiffness solves (sweep and peak refinement)
};

// The steady response at one frequency (the forcing's frequency_hz is ignored; `frequency_hz`
// is used). Throws std::invalid_argument for inconsistent input, InputError naming the field
// when the response is not finite (the dynamic stiffness is singular at that frequency).
std::vector<BladeHarmonic> steady_response(const std::vector<BladeProperties>& blades,
                                           const FlowConditions& flow, const RotorAeroModel& model,
                                           const EngineOrderForcing& forcing, double frequency_hz,
                                           bool coupling = true,
                                           const InterbladeCoupling& interblade = {});

// The sweep of `options` with every blade's peaks (forcing.frequency_hz is ignored).
ForcedResponse forced_response(const std::vector<BladeProperties>& blades,
                               const FlowConditions& flow, const RotorAeroModel& model,
                               const EngineOrderForcing& forcing,
                               const ForcedResponseOptions& options,
                               const InterbladeCoupling& interblade = {});

// Mistuned amplitude magnification: the largest peak over the blades of the mistuned rotor over
// the largest of the tuned rotor, per DOF (0 when the tuned rotor's peak is 0).
struct AmplitudeMagnification {
  double h = 0.0;
  double alpha = 0.0;
  int h_blade = 0;      // the blade of the mistuned rotor's largest |h|
  int alpha_blade = 0;  // and of its largest |alpha|
};
AmplitudeMagnification amplitude_magnification(const ForcedResponse& mistuned,
                                               const ForcedResponse& tuned);

}  // namespace indicial
