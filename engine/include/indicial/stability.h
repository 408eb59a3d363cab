// Aeroelastic stability (SPEC section 7): with its lag states the rotor is the finite linear
// system z' = A z (structure of every blade, fitted aerodynamics, no external forcing). Its
// eigenvalues lambda [1/s] give every mode's frequency Im(lambda) / (2 pi) [Hz], damping ratio
// -Re(lambda) / |lambda| and decay time -1/Re(lambda) [s].
//
// Which eigenvalues are modes of the blades: the system is assembled in traveling-wave
// coordinates; each eigenvector's share in the blade states is measured with the states scaled
// to a common velocity (omega0 h, h', mu y for bending lags, omega0 mu y for pitching lags, with
// omega0 the mean in-vacuum frequency). Per traveling wave there are four blade eigenvalues
// (two DOF, both signs of frequency): the 4 B eigenvalues of largest share are the structural
// ones, the others are the nearly real roots of the shed-wake lag states. The functions below
// list the structural modes of positive frequency, sorted by frequency.
#pragma once

#include <optional>
#include <vector>

#include "indicial/aero_model.h"
#include "indicial/march.h"
#include "indicial/structure.h"

namespace indicial {

struct AeroelasticMode {
  Complex eigenvalue;                // lambda [1/s]
  double frequency_hz = 0.0;         // Im(lambda) / (2 pi)
  double damping_ratio = 0.0;        // -Re(lambda) / |lambda|
  std::optional<double> decay_time;  // -1 / Re(lambda) [s]; empty when the mode does not decay
  double structural_share = 0.0;     // share of the eigenvector in the blade states, 0..1
};

struct IbpaModes {
  double ibpa = 0.0;  // beta [rad]
  std::vector<AeroelasticMode> modes;
};

// A tuned rotor: one small system per interblade phase angle l = 0..B-1.
std::vector<IbpaModes> tuned_rotor_modes(const BladeProperties& blade, const FlowConditions& flow,
                                         const RotorAeroModel& model, bool coupling = true);

// The whole rotor, every blade with its own properties (one dense system of all phase angles,
// size B (4 + lag states per IBPA); cost O(size^3)).
std::vector<AeroelasticMode> rotor_modes(const std::vector<BladeProperties>& blades,
                                         const FlowConditions& flow, const RotorAeroModel& model,
                                         bool coupling = true);

// Per blade and DOF the decay time of the structural mode that dominates its response to the
// given start (SPEC 6 start of motion: the initial state projected on the eigenvectors; the
// mode of largest amplitude in that blade's h or alpha). Tuned rotors are solved per IBPA.
struct BladeDecayTimes {
  std::optional<double> bending;  // [s]
  std::optional<double> torsion;  // [s]
};
std::vector<BladeDecayTimes> eigen_decay_times(const std::vector<BladeProperties>& blades,
                                               const FlowConditions& flow,
                                               const RotorAeroModel& model,
                                               const InitialConditions& initial,
                                               bool coupling = true);

}  // namespace indicial
