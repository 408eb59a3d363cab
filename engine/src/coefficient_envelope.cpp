#include "indicial/coefficient_envelope.h"

#include <cmath>
#include <sstream>

#include "cascade_kernel.h"
#include "indicial/input_error.h"
#include "wake_field.h"

namespace indicial {
namespace {

std::string text(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

double degrees(double radians) { return radians * 180.0 / kPi; }

}  // namespace

void check_coefficient_envelope(const Cascade& cascade, double max_abs_reduced_frequency) {
  const CoefficientEnvelope& envelope = kCoefficientEnvelope;
  const double pitch = cascade.pitch_chord_ratio;
  if (!(pitch >= envelope.min_pitch_chord_ratio && pitch <= envelope.max_pitch_chord_ratio)) {
    throw InputError("cascade/pitch_chord_ratio", "pitch_chord_ratio " + text(pitch) +
                                                      " is outside the solver's envelope [" +
                                                      text(envelope.min_pitch_chord_ratio) + ", " +
                                                      text(envelope.max_pitch_chord_ratio) + "]");
  }
  // With s/c inside its range, the stagger decides h = s cos(xi) and R = s / cos(xi).
  const double cosine = std::cos(cascade.stagger);
  const double row_spacing = pitch * cosine;
  const double wake_scale = pitch / cosine;
  if (!(std::abs(cascade.stagger) < kPi / 2.0 && row_spacing >= envelope.min_row_spacing &&
        wake_scale <= envelope.max_wake_scale)) {
    const double limit =
        std::acos(std::max(envelope.min_row_spacing / pitch, pitch / envelope.max_wake_scale));
    throw InputError("cascade/stagger_deg",
                     "stagger " + text(degrees(cascade.stagger)) + " deg at s/c " + text(pitch) +
                         " is outside the solver's envelope: s cos(stagger)/c >= " +
                         text(envelope.min_row_spacing) +
                         " and s/(c cos(stagger)) <= " + text(envelope.max_wake_scale) +
                         ", i.e. |stagger| <= " + text(degrees(limit)) + " deg at this s/c");
  }
  if (!(std::abs(cascade.elastic_axis - 0.5) <= envelope.max_elastic_axis_offset)) {
    throw InputError("cascade/elastic_axis",
                     "elastic_axis " + text(cascade.elastic_axis) + " must lie within " +
                         text(envelope.max_elastic_axis_offset) + " chords of mid-chord");
  }
  if (!(cascade.mach >= 0.0 && cascade.mach <= envelope.max_mach)) {
    throw InputError("cascade/mach", "mach " + text(cascade.mach) +
                                         " is outside the solver's envelope 0 <= mach <= " +
                                         text(envelope.max_mach) + " (subsonic flow)");
  }
  if (!(max_abs_reduced_frequency <= envelope.max_reduced_frequency)) {
    throw InputError("reduced_frequencies", "|k| = " + text(max_abs_reduced_frequency) +
                                                " is outside the solver's envelope |k| <= " +
                                                text(envelope.max_reduced_frequency));
  }
}

int initial_galerkin_terms(const Cascade& cascade) {
  // The neighbours' vortices sit h = s cos(xi) from the chord line; the Galerkin error falls
  // like exp(-c h N) with c ~ 2.5, so N ~ 1/h keeps it below 1e-12.
  const double spacing = cascade.pitch_chord_ratio * std::cos(cascade.stagger);
  if (spacing >= 0.75) return 24;
  if (spacing >= 0.4) return 32;
  if (spacing >= 0.25) return 48;
  return 8 * static_cast<int>(std::ceil(1.5 / spacing));
}

SolverWork solver_work(const Cascade& cascade, int terms, double max_reduced_frequency) {
  // The far field decays slowest at beta = 0 (the most exponentials).
  const CascadeKernel kernel(cascade, 0.0);
  SolverWork work;
  work.terms = terms;
  work.field_points = static_cast<int>(CoefficientSolver::field_points(terms).size());
  work.wake_nodes = WakeField::kPanelPoints *
                    WakeField::near_panels(kernel.row_spacing(), CoefficientSolver::kNearWakeLength,
                                           max_reduced_frequency);
  work.far_field_terms =
      2 * WakeField::far_field_terms(kernel, CoefficientSolver::kNearWakeLength) + 1;
  const std::int64_t points = work.field_points;
  work.kernel_evaluations = points * (points + work.wake_nodes + work.far_field_terms);
  return work;
}

}  // namespace indicial
