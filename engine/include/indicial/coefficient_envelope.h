// The validity envelope of the coefficient solver: the geometries and frequencies for which it
// guarantees its accuracy (relative error <= CoefficientOptions::tolerance, 1e-10 by default)
// within a bounded amount of work. Outside, it refuses the input with InputError before any work.
//
// The work grows as the row spacing h = s cos(xi)/c shrinks (the neighbours' vortices come
// close to the chord: more Galerkin terms and wake panels), as the wake length scale
// R = s/(c cos(xi)) grows (more far-field exponentials) and as |k| grows (finer wake panels).
#pragma once

#include "indicial/cascade.h"
#include "indicial/coefficients.h"

namespace indicial {

struct CoefficientEnvelope {
  double min_row_spacing = 0.1;        // h = s cos(xi)/c >= this
  double max_wake_scale = 1000.0;      // R = s/(c cos(xi)) <= this
  double min_pitch_chord_ratio = 0.1;  // s/c (h <= s/c, so h >= 0.1 needs s/c >= 0.1)
  double max_pitch_chord_ratio = 1000.0;
  double max_elastic_axis_offset = 10.0;  // |x_ea/c - 0.5| <= this
  double max_reduced_frequency = 100.0;   // |k| <= this
  double max_mach = 0.95;                 // 0 <= M <= this (the acoustic mode sums grow as M -> 1)
  int max_terms = 270;                    // Galerkin terms the automatic choice may reach
  // Kernel evaluations of one solver set-up anywhere inside the envelope (SolverWork), reached
  // at h = 0.1, R = 1000 (s/c = 10, stagger 89.43 deg), |k| = 100 and the most terms.
  std::int64_t max_kernel_evaluations = 4'200'000;
};

inline constexpr CoefficientEnvelope kCoefficientEnvelope{};

// Throws InputError naming "cascade/pitch_chord_ratio", "cascade/stagger_deg",
// "cascade/elastic_axis", "cascade/mach" or "reduced_frequencies" with the envelope when the input
// is outside.
void check_coefficient_envelope(const Cascade& cascade, double max_abs_reduced_frequency);

// The Galerkin terms the automatic resolution starts from: 24, 32 or 48 for h >= 0.75, 0.4, 0.25,
// and 12/h (rounded up to a multiple of 8) below.
int initial_galerkin_terms(const Cascade& cascade);

// The work of one solver set-up with `terms` terms, before it starts.
SolverWork solver_work(const Cascade& cascade, int terms, double max_reduced_frequency);

}  // namespace indicial
