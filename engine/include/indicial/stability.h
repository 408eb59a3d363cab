// Aeroelastic stability (theory.md section 6): with its lag states the rotor is the finite linear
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
//
// Each takes the structural coupling between blades last (none by default): uniform coupling
// keeps a tuned rotor's waves apart, mistuned coupling is solved as a mistuned rotor.
#pragma once

#include <optional>
#include <vector>

#include "indicial/aero_model.h"
#include "indicial/interblade_coupling.h"
#include "indicial/march.h"
#include "indicial/structure.h"

namespace indicial {

struct AeroelasticMode {
  Complex eigenvalue;                // lambda [1/s]
  double frequency_hz = 0.0;         // Im(lambda) / (2 pi)
  double damping_ratio = 0.0;        // -Re(lambda) / |lambda|
  std::optional<double> decay_time;  // -1 / Re(lambda) [s]; empty when the mode does not decay
  double structural_share = 0.0;     // share of the eigenvector in the blade states, 0..1
  // K_h |h|^2 / (K_h |h|^2 + K_a |alpha|^2) of the blade motion over the waves, with the mean
  // blade's stiffnesses: the share of the mode's strain energy in bending, 0..1.
  double bending_share = 0.0;
};

struct IbpaModes {
  double ibpa = 0.0;  // beta [rad]
  std::vector<AeroelasticMode> modes;
};

// A structural mode of the whole rotor and where it lives. Shares are of |h|^2 + |alpha|^2 with h
// in chords (the mode's blade motion), each list summing to 1.
struct RotorMode {
  AeroelasticMode mode;
  std::vector<double> blade_participation;  // [n], blade n's share
  std::vector<double> ibpa_content;         // [l], the traveling wave beta_l = 2 pi l / B's share
  int dominant_blade = 0;                   // the blade of largest participation
  double dominant_ibpa = 0.0;               // beta [rad] of the wave of largest ibpa_content
};

// A tuned rotor: one small system per interblade phase angle l = 0..B-1. A mistuned coupling
// between blades enters by its average over the rotor (the part of it that keeps the waves
// apart: for springs, the mean over the interfaces).
std::vector<IbpaModes> tuned_rotor_modes(const BladeProperties& blade, const FlowConditions& flow,
                                         const RotorAeroModel& model, bool coupling = true,
                                         const InterbladeCoupling& interblade = {});

// The whole rotor, every blade with its own properties (one dense system of all phase angles,
// size B (4 + lag states per IBPA); cost O(size^3)): its structural modes and where each lives.
std::vector<RotorMode> rotor_mode_shapes(const std::vector<BladeProperties>& blades,
                                         const FlowConditions& flow, const RotorAeroModel& model,
                                         bool coupling = true,
                                         const InterbladeCoupling& interblade = {});

// The modes of rotor_mode_shapes alone.
std::vector<AeroelasticMode> rotor_modes(const std::vector<BladeProperties>& blades,
                                         const FlowConditions& flow, const RotorAeroModel& model,
                                         bool coupling = true,
                                         const InterbladeCoupling& interblade = {});

// Per blade and DOF the decay time of the structural mode that dominates its response to the
// given start (theory.md (5.10) start of motion: the initial state projected on the eigenvectors;
// the mode of largest amplitude in that blade's h or alpha). Tuned rotors are solved per IBPA.
struct BladeDecayTimes {
  std::optional<double> bending;  // [s]
  std::optional<double> torsion;  // [s]
};
std::vector<BladeDecayTimes> eigen_decay_times(const std::vector<BladeProperties>& blades,
                                               const FlowConditions& flow,
                                               const RotorAeroModel& model,
                                               const InitialConditions& initial,
                                               bool coupling = true,
                                               const InterbladeCoupling& interblade = {});

// The least-damped structural modes of a mistuned rotor (smallest damping ratio first) without
// the dense eigenproblem: shift-invert Arnoldi on the rotor's system, the shift just right of
// the imaginary axis at the frequency of the mean blade's least-damped tuned mode. Each shifted
// solve eliminates the lag and velocity states and solves with one 2B x 2B LU factorisation.
// The Krylov basis grows until the least-damped converged mode is the same at two sizes and at
// least `count` blade modes have converged (residual 1e-10); it throws when max(400, 8 B) vectors
// do not settle. Only count = 2 B (every blade mode of positive frequency) guarantees the least
// damped: a smaller count stops at the modes nearest the shift. Systems of at most `dense_limit`
// states are solved densely instead (every blade mode, exactly, for less than the search costs
// there); 0 always searches.
struct LeastDampedModes {
  std::vector<RotorMode> modes;  // the converged structural modes, least damped first
  int krylov_dimension = 0;      // Arnoldi vectors = shifted solves (0: solved densely)
};
LeastDampedModes least_damped_modes(const std::vector<BladeProperties>& blades,
                                    const FlowConditions& flow, const RotorAeroModel& model,
                                    bool coupling = true, int count = 8, int dense_limit = 256,
                                    const InterbladeCoupling& interblade = {});

// The stability verdict of a rotor: the least-damped structural mode of the whole rotor (per
// IBPA for a tuned rotor, least_damped_modes of all 2 B blade modes for a mistuned one) and
// whether every mode decays.
struct RotorStability {
  bool stable = true;      // the least-damped mode decays (damping ratio > 0)
  bool mistuned = false;   // the modes are of the whole mistuned rotor, not per IBPA
  RotorMode least_damped;  // for a tuned rotor: a single traveling wave
  int modes_examined = 0;  // blade modes of positive frequency computed
};
RotorStability rotor_stability(const std::vector<BladeProperties>& blades,
                               const FlowConditions& flow, const RotorAeroModel& model,
                               bool coupling = true, const InterbladeCoupling& interblade = {});

}  // namespace indicial
