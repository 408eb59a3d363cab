#include "indicial/mistuning_sweep.h"

#include <limits>
#include <string>

#include "indicial/input_error.h"
#include "rotor_structure.h"

namespace indicial {
namespace {

void require_deviation(double sigma, const char* property) {
  if (!(sigma >= 0.0 && sigma <= kMaxMistuningDeviation)) {
    throw InputError(std::string("distribution/standard_deviation/") + property,
                     "must lie in [0, " + std::to_string(kMaxMistuningDeviation) + "]");
  }
}

void require_pattern_list(const std::vector<double>& deviations, int blades, int index,
                          const char* property) {
  const std::string field =
      "distribution/patterns/" + std::to_string(index) + "/" + std::string(property);
  if (deviations.empty()) return;
  if (static_cast<int>(deviations.size()) != blades)
    throw InputError(field, "needs one deviation per blade (" + std::to_string(blades) + ")");
  for (double d : deviations) {
    if (!(d > -1.0 && d < 1e3)) throw InputError(field, "every deviation must lie in (-1, 1000)");
  }
}

// The stability verdict of a sample's rotor: per IBPA when its waves are independent, else from
// the dense solve of every mode of the whole rotor, exact at the sizes a sweep allows.
RotorStability sample_stability(const std::vector<BladeProperties>& blades,
                                const MistuningSweep& sweep, const RotorAeroModel& model) {
  if (!detail::RotorStructure(blades, sweep.flow, sweep.blades, sweep.interblade).mistuned())
    return rotor_stability(blades, sweep.flow, model, sweep.coupling, sweep.interblade);
  const LeastDampedModes dense =
      least_damped_modes(blades, sweep.flow, model, sweep.coupling, 1,
                         std::numeric_limits<int>::max(), sweep.interblade);
  RotorStability stability;
  stability.mistuned = true;
  stability.least_damped = dense.modes.front();
  stability.modes_examined = static_cast<int>(dense.modes.size());
  stability.stable = stability.least_damped.mode.damping_ratio > 0.0;
  return stability;
}

}  // namespace

int MistuningSweep::sample_count() const {
  return patterns.empty() ? distribution.samples : static_cast<int>(patterns.size());
}

MistuningPattern MistuningSweep::pattern(int index) const {
  return patterns.empty() ? sample_pattern(distribution, blades, index) : patterns.at(index);
}

void validate(const MistuningSweep& sweep) {
  if (!sweep.patterns.empty()) {
    for (std::size_t i = 0; i < sweep.patterns.size(); ++i) {
      const MistuningPattern& p = sweep.patterns[i];
      const int index = static_cast<int>(i);
      require_pattern_list(p.frequency, sweep.blades, index, "frequency");
      require_pattern_list(p.bending_stiffness, sweep.blades, index, "bending_stiffness");
      require_pattern_list(p.torsion_stiffness, sweep.blades, index, "torsion_stiffness");
      require_pattern_list(p.mass, sweep.blades, index, "mass");
    }
    return;
  }
  if (sweep.distribution.samples < 1)
    throw InputError("distribution/samples", "needs at least one sample");
  require_deviation(sweep.distribution.frequency_deviation, "frequency");
  require_deviation(sweep.distribution.bending_stiffness_deviation, "bending_stiffness");
  require_deviation(sweep.distribution.torsion_stiffness_deviation, "torsion_stiffness");
  require_deviation(sweep.distribution.mass_deviation, "mass");
}

TunedReference tuned_reference(const MistuningSweep& sweep, const RotorAeroModel& model) {
  const std::vector<BladeProperties> tuned(sweep.blades, sweep.nominal);
  TunedReference reference{sample_stability(tuned, sweep, model), std::nullopt};
  if (sweep.forced) {
    ForcedResponseOptions options = sweep.forced->options;
    options.coupling = sweep.coupling;
    reference.forced =
        forced_response(tuned, sweep.flow, model, sweep.forced->forcing, options, sweep.interblade);
  }
  return reference;
}

bool SweepSample::operator==(const SweepSample& other) const {
  const auto same_magnification = [](const AmplitudeMagnification& a,
                                     const AmplitudeMagnification& b) {
    return a.h == b.h && a.alpha == b.alpha && a.h_blade == b.h_blade &&
           a.alpha_blade == b.alpha_blade;
  };
  return index == other.index && seed == other.seed &&
         least_damping_ratio == other.least_damping_ratio &&
         least_damped_frequency_hz == other.least_damped_frequency_hz && flutter == other.flutter &&
         magnification.has_value() == other.magnification.has_value() &&
         (!magnification || same_magnification(*magnification, *other.magnification));
}

SweepSample run_sample(const MistuningSweep& sweep, const RotorAeroModel& model,
                       const TunedReference& tuned, int index) {
  const std::vector<BladeProperties> blades =
      mistuned_blades(sweep.nominal, sweep.blades, sweep.pattern(index));
  const RotorStability stability = sample_stability(blades, sweep, model);
  SweepSample sample;
  sample.index = index;
  sample.seed = sweep.patterns.empty() ? sample_seed(sweep.distribution.seed, index) : 0;
  sample.least_damping_ratio = stability.least_damped.mode.damping_ratio;
  sample.least_damped_frequency_hz = stability.least_damped.mode.frequency_hz;
  sample.flutter = !stability.stable;
  if (sweep.forced && tuned.forced) {
    ForcedResponseOptions options = sweep.forced->options;
    options.coupling = sweep.coupling;
    const ForcedResponse response = forced_response(
        blades, sweep.flow, model, sweep.forced->forcing, options, sweep.interblade);
    sample.magnification = amplitude_magnification(response, *tuned.forced);
  }
  return sample;
}

SweepOutcome run_sweep(const MistuningSweep& sweep, const RotorAeroModel& model) {
  validate(sweep);
  SweepOutcome outcome;
  outcome.tuned = tuned_reference(sweep, model);
  for (int i = 0; i < sweep.sample_count(); ++i)
    outcome.samples.push_back(run_sample(sweep, model, outcome.tuned, i));
  outcome.statistics = sweep_statistics(outcome.samples, sweep.blades);
  return outcome;
}

}  // namespace indicial
