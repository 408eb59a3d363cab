// Mistuning statistics: a rotor analysed over many mistuning patterns, drawn at random from a
// seeded distribution or listed, with the statistics of its stability and forced response.
//
// Sample i is drawn from its own generator, seeded by sample_seed(seed, i), so that any sample
// is reproduced alone from (seed, i) and the sweep may be split into tasks at will. The
// generator is std::mt19937_64, whose output the C++ standard fixes bit for bit; normal deviates
// are made from it by the Box-Muller transform written here (std::normal_distribution is not
// specified bit for bit).
//
// The statistics are a reduction of the per-sample records in index order (sweep_statistics),
// so they do not depend on how the samples were grouped into tasks: a sweep run in one process
// and the same sweep run as tasks and merged give the same numbers bit for bit.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "indicial/aero_model.h"
#include "indicial/forced_response.h"
#include "indicial/interblade_coupling.h"
#include "indicial/march.h"
#include "indicial/stability.h"
#include "indicial/structure.h"

namespace indicial {

// Relative per-blade deviations d of the nominal blade, each list empty (no deviation) or one
// value per blade, each > -1:
//   frequency: K_h and K_a scaled by (1 + d)^2 (both in-vacuum frequencies scaled by 1 + d);
//   bending_stiffness, torsion_stiffness: K_h, K_a scaled by 1 + d;
//   mass: m and I_G scaled by 1 + d (the radius of gyration kept).
struct MistuningPattern {
  std::vector<double> frequency;
  std::vector<double> bending_stiffness;
  std::vector<double> torsion_stiffness;
  std::vector<double> mass;

  bool operator==(const MistuningPattern&) const = default;
};

// The blades of a pattern: the nominal blade with each blade's deviations applied.
std::vector<BladeProperties> mistuned_blades(const BladeProperties& nominal, int blades,
                                             const MistuningPattern& pattern);

// Every blade's deviation of each property drawn independently from a normal distribution of
// mean 0 and the given relative standard deviation, truncated to |d| <= 3 sigma (a draw beyond
// is redrawn from the same stream). sigma <= kMaxMistuningDeviation keeps 1 + d >= 0.25 > 0.
inline constexpr double kMaxMistuningDeviation = 0.25;
struct MistuningDistribution {
  std::uint64_t seed = 0;
  int samples = 0;                   // N >= 1
  double frequency_deviation = 0.0;  // sigma of d for the frequency, >= 0
  double bending_stiffness_deviation = 0.0;
  double torsion_stiffness_deviation = 0.0;
  double mass_deviation = 0.0;
};

// The seed of sample i's generator: the splitmix64 finaliser of seed + (i + 1) * golden gamma.
std::uint64_t sample_seed(std::uint64_t seed, int index);

// Sample i of the distribution for a rotor of `blades` blades (draws in the order frequency,
// bending, torsion, mass; blade 0 first).
MistuningPattern sample_pattern(const MistuningDistribution& distribution, int blades, int index);

// The forced response each sample is to be compared with the tuned rotor on.
struct SweepForcing {
  EngineOrderForcing forcing;     // frequency_hz unused
  ForcedResponseOptions options;  // the frequency sweep
};

// A mistuning sweep: the rotor, and either a distribution or an explicit list of patterns.
struct MistuningSweep {
  BladeProperties nominal;
  int blades = 0;
  FlowConditions flow;
  bool coupling = true;  // C_La and C_Mh on
  InterbladeCoupling interblade;
  MistuningDistribution distribution;      // used when `patterns` is empty
  std::vector<MistuningPattern> patterns;  // explicit patterns, sample i = patterns[i]
  std::optional<SweepForcing> forced;      // the forced response of every sample, when given

  int sample_count() const;
  // Sample i's pattern: patterns[i], or the distribution's draw.
  MistuningPattern pattern(int index) const;
};

// Throws InputError naming the field (as in the request documents) for a sweep that cannot be
// run: no samples, a deviation outside [0, kMaxMistuningDeviation], a pattern of the wrong length
// or with a deviation <= -1.
void validate(const MistuningSweep& sweep);

// What every sample is compared with: the tuned rotor's stability and forced response.
struct TunedReference {
  RotorStability stability;
  std::optional<ForcedResponse> forced;
};
TunedReference tuned_reference(const MistuningSweep& sweep, const RotorAeroModel& model);

// One sample's outcome.
struct SweepSample {
  int index = 0;
  std::uint64_t seed = 0;            // sample_seed(distribution.seed, index); 0 for listed patterns
  double least_damping_ratio = 0.0;  // of the least-damped structural mode of the rotor
  double least_damped_frequency_hz = 0.0;
  bool flutter = false;  // the least-damped mode does not decay (damping ratio <= 0)
  std::optional<AmplitudeMagnification> magnification;  // when the sweep has a forced response

  bool operator==(const SweepSample&) const;
};

// Sample i: the rotor_stability of its blades and, when the sweep has one, the magnification of
// its forced response against the tuned rotor's.
SweepSample run_sample(const MistuningSweep& sweep, const RotorAeroModel& model,
                       const TunedReference& tuned, int index);

// Order statistics and moments of one quantity over the samples. Quantiles interpolate the sorted
// values linearly (the sample quantile of rank q (N - 1)); the standard deviation is the sample
// one (divisor N - 1; 0 for one sample).
inline constexpr double kSweepQuantiles[] = {0.05, 0.25, 0.5, 0.75, 0.95};
struct SampleDistribution {
  double mean = 0.0;
  double standard_deviation = 0.0;
  double min = 0.0;
  double max = 0.0;
  int min_index = 0;  // the sample of the min (the first one on ties)
  int max_index = 0;
  std::vector<double> quantiles;  // at kSweepQuantiles
};

// A binomial proportion with its 95 % Wilson score interval.
struct Proportion {
  int count = 0;
  double estimate = 0.0;  // count / N
  double lower = 0.0;
  double upper = 0.0;
};

struct SweepStatistics {
  int samples = 0;
  SampleDistribution least_damping_ratio;
  Proportion flutter;
  std::optional<SampleDistribution> magnification_h;  // when the sweep has a forced response
  std::optional<SampleDistribution> magnification_alpha;
  double whitehead_bound = 0.0;  // (1 + sqrt(B)) / 2, the largest magnification of B blades
  int worst_index = 0;           // the sample of the smallest least damping ratio
};

// The reduction of the records, sorted by index first: independent of their order on entry.
// Throws std::invalid_argument when the indices are not exactly 0..N-1.
SweepStatistics sweep_statistics(std::vector<SweepSample> samples, int blades);

// 95 % Wilson score interval of count successes out of n trials.
Proportion wilson_interval(int count, int n);

// The tuned reference, every sample in order, then the statistics.
struct SweepOutcome {
  TunedReference tuned;
  std::vector<SweepSample> samples;
  SweepStatistics statistics;
};
SweepOutcome run_sweep(const MistuningSweep& sweep, const RotorAeroModel& model);

}  // namespace indicial
