// Mistuning sweeps: the seeded draws (reproducible per sample, normal and truncated as stated),
// the reduction's independence of the grouping of the samples, the zero-deviation limit (the
// tuned rotor exactly), the probability of flutter against a direct count, the magnification
// against the tuned rotor and Whitehead's bound, and the refusal of sweeps that cannot be run.
#include "indicial/mistuning_sweep.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "aero_test_models.h"
#include "indicial/input_error.h"

using namespace indicial;
using namespace indicial::test;

namespace {

MistuningSweep frequency_sweep(int blades, double sigma, int samples, double velocity = 75.0) {
  MistuningSweep sweep;
  sweep.nominal = reference_blade();
  sweep.blades = blades;
  sweep.flow = {1.225, velocity, 0.10};
  sweep.distribution.seed = 20261215;
  sweep.distribution.samples = samples;
  sweep.distribution.frequency_deviation = sigma;
  return sweep;
}

// Engine order 1 forcing in lift, swept over the blades' first resonance.
SweepForcing lift_forcing() {
  SweepForcing forced;
  forced.forcing.engine_order = 1;
  forced.forcing.lift_amplitude = 50.0;
  for (int i = 0; i <= 60; ++i) forced.options.frequencies_hz.push_back(85.0 + 45.0 * i / 60);
  return forced;
}

void check_same(const SampleDistribution& a, const SampleDistribution& b) {
  CHECK(a.mean == b.mean);
  CHECK(a.standard_deviation == b.standard_deviation);
  CHECK(a.min == b.min);
  CHECK(a.max == b.max);
  CHECK(a.min_index == b.min_index);
  CHECK(a.max_index == b.max_index);
  CHECK(a.quantiles == b.quantiles);
}

}  // namespace

TEST_CASE("sample i of a sweep is reproduced alone from the seed and its index", "[mistuning]") {
  const MistuningSweep sweep = frequency_sweep(4, 0.03, 9);
  const RotorAeroModel model = rotor_model(4, synthetic_model);
  const SweepOutcome outcome = run_sweep(sweep, model);
  const TunedReference tuned = tuned_reference(sweep, model);
  for (int i : {8, 3, 0}) {
    CHECK(run_sample(sweep, model, tuned, i) == outcome.samples[i]);
    CHECK(outcome.samples[i].seed == sample_seed(sweep.distribution.seed, i));
  }
  CHECK(sample_pattern(sweep.distribution, 4, 5) == sample_pattern(sweep.distribution, 4, 5));
  CHECK(!(sample_pattern(sweep.distribution, 4, 5) == sample_pattern(sweep.distribution, 4, 6)));
  // The generator's output is fixed by the standard: the 10000th word of a default-seeded
  // std::mt19937_64 is 9981545732273789042 ([rand.predef]).
  std::mt19937_64 generator;
  generator.discard(9999);
  CHECK(generator() == 9981545732273789042ull);
}

TEST_CASE("the deviations are normal, truncated at three standard deviations", "[mistuning]") {
  MistuningDistribution distribution;
  distribution.seed = 7;
  distribution.mass_deviation = 0.1;
  const int blades = 8, samples = 2500;
  double sum = 0.0, squares = 0.0, largest = 0.0;
  int within_one = 0;
  for (int i = 0; i < samples; ++i) {
    const MistuningPattern pattern = sample_pattern(distribution, blades, i);
    REQUIRE(pattern.frequency.empty());
    REQUIRE(static_cast<int>(pattern.mass.size()) == blades);
    for (double d : pattern.mass) {
      sum += d;
      squares += d * d;
      largest = std::max(largest, std::abs(d));
      within_one += std::abs(d) <= 0.1;
    }
  }
  const double n = blades * samples;
  // Truncated at 3 sigma: variance sigma^2 (1 - 6 phi(3) / (2 Phi(3) - 1)), P(|z| <= 1) =
  // (2 Phi(1) - 1) / (2 Phi(3) - 1).
  const double phi3 = std::exp(-4.5) / std::sqrt(2.0 * kPi);
  const double inside3 = std::erf(3.0 / std::sqrt(2.0));
  const double variance = 0.01 * (1.0 - 6.0 * phi3 / inside3);
  CHECK(largest <= 0.3);
  CHECK(std::abs(sum / n) < 4.0 * std::sqrt(variance / n));
  CHECK(squares / n == Approx(variance).epsilon(0.03));
  CHECK(within_one / n == Approx(std::erf(1.0 / std::sqrt(2.0)) / inside3).epsilon(0.02));
}

TEST_CASE("a frequency deviation scales both in-vacuum frequencies by 1 + d", "[mistuning]") {
  MistuningPattern pattern;
  pattern.frequency = {0.1, -0.05, 0.0};
  pattern.mass = {0.0, 0.0, 0.2};
  const std::vector<BladeProperties> blades = mistuned_blades(reference_blade(), 3, pattern);
  // The reference blade's two frequencies nearly coincide: the roots of the frequency equation
  // carry round-off of ~1e-11 relative from its small discriminant.
  const InVacuumFrequencies nominal = in_vacuum_frequencies(reference_blade());
  for (int n = 0; n < 2; ++n) {
    const InVacuumFrequencies f = in_vacuum_frequencies(blades[n]);
    CHECK(f.first_hz == Approx(nominal.first_hz * (1.0 + pattern.frequency[n])).epsilon(1e-9));
    CHECK(f.second_hz == Approx(nominal.second_hz * (1.0 + pattern.frequency[n])).epsilon(1e-9));
  }
  // A mass deviation scales m and I_G together: both frequencies by 1 / sqrt(1 + d).
  const InVacuumFrequencies heavy = in_vacuum_frequencies(blades[2]);
  CHECK(heavy.first_hz == Approx(nominal.first_hz / std::sqrt(1.2)).epsilon(1e-9));
  CHECK(heavy.second_hz == Approx(nominal.second_hz / std::sqrt(1.2)).epsilon(1e-9));
}

TEST_CASE("a sample's least damping is the least of every mode of the whole rotor", "[mistuning]") {
  // B = 24: more states than rotor_stability solves densely (its search is not used here).
  const MistuningSweep sweep = frequency_sweep(24, 0.02, 1);
  const RotorAeroModel model = rotor_model(24, synthetic_model);
  const SweepSample sample = run_sample(sweep, model, tuned_reference(sweep, model), 0);
  double least = INFINITY;
  for (const AeroelasticMode& mode :
       rotor_modes(mistuned_blades(sweep.nominal, 24, sweep.pattern(0)), sweep.flow, model))
    least = std::min(least, mode.damping_ratio);
  CHECK(sample.least_damping_ratio == least);
}

TEST_CASE("the statistics do not depend on how the samples are grouped", "[mistuning]") {
  MistuningSweep sweep = frequency_sweep(4, 0.03, 12);
  sweep.forced = lift_forcing();
  const SweepOutcome outcome = run_sweep(sweep, rotor_model(4, synthetic_model));
  // Three groups of shuffled records, concatenated in another order.
  std::vector<SweepSample> shuffled = outcome.samples;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937_64(3));
  std::vector<SweepSample> regrouped(shuffled.begin() + 8, shuffled.end());
  regrouped.insert(regrouped.end(), shuffled.begin(), shuffled.begin() + 3);
  regrouped.insert(regrouped.end(), shuffled.begin() + 3, shuffled.begin() + 8);
  const SweepStatistics merged = sweep_statistics(regrouped, 4);
  const SweepStatistics& direct = outcome.statistics;
  check_same(merged.least_damping_ratio, direct.least_damping_ratio);
  REQUIRE(merged.magnification_h);
  check_same(*merged.magnification_h, *direct.magnification_h);
  check_same(*merged.magnification_alpha, *direct.magnification_alpha);
  CHECK(merged.flutter.count == direct.flutter.count);
  CHECK(merged.worst_index == direct.worst_index);
  // The reduction is the textbook one, recomputed here in index order.
  double sum = 0.0;
  for (const SweepSample& s : outcome.samples) sum += s.least_damping_ratio;
  CHECK(direct.least_damping_ratio.mean == Approx(sum / 12).epsilon(1e-14));
  CHECK(direct.least_damping_ratio.min == outcome.samples[direct.worst_index].least_damping_ratio);
  // A missing or repeated sample is refused.
  regrouped.pop_back();
  CHECK_THROWS_AS(sweep_statistics(regrouped, 4), std::invalid_argument);
  regrouped.push_back(regrouped.front());
  CHECK_THROWS_AS(sweep_statistics(regrouped, 4), std::invalid_argument);
}

TEST_CASE("a sweep without deviation is the tuned rotor exactly", "[mistuning]") {
  MistuningSweep sweep = frequency_sweep(5, 0.0, 4);
  sweep.forced = lift_forcing();
  const RotorAeroModel model = rotor_model(5, synthetic_model);
  const SweepOutcome outcome = run_sweep(sweep, model);
  const RotorStability tuned =
      rotor_stability(std::vector<BladeProperties>(5, reference_blade()), sweep.flow, model);
  for (const SweepSample& sample : outcome.samples) {
    CHECK(sample.least_damping_ratio == tuned.least_damped.mode.damping_ratio);
    CHECK(sample.flutter == !tuned.stable);
    REQUIRE(sample.magnification);
    CHECK(sample.magnification->h == 1.0);
    CHECK(sample.magnification->alpha == 1.0);
  }
  CHECK(outcome.statistics.least_damping_ratio.standard_deviation == 0.0);
  CHECK(outcome.statistics.magnification_h->max == 1.0);
}

TEST_CASE("the probability of flutter is the share of samples whose least damping is <= 0",
          "[mistuning]") {
  const RotorAeroModel model = rotor_model(4, synthetic_model);
  const std::vector<BladeProperties> tuned(4, reference_blade());
  // The velocity where the tuned rotor's least damping vanishes, by bisection.
  const auto least_damping = [&](double velocity) {
    return rotor_stability(tuned, {1.225, velocity, 0.10}, model).least_damped.mode.damping_ratio;
  };
  double stable = 20.0, unstable = 100.0;
  REQUIRE(least_damping(stable) > 0.0);
  REQUIRE(least_damping(unstable) < 0.0);
  for (int i = 0; i < 30; ++i) {
    const double middle = 0.5 * (stable + unstable);
    (least_damping(middle) > 0.0 ? stable : unstable) = middle;
  }
  const MistuningSweep sweep = frequency_sweep(4, 0.05, 24, stable);
  const SweepOutcome outcome = run_sweep(sweep, model);
  int fluttering = 0;
  for (int i = 0; i < 24; ++i) {
    const std::vector<BladeProperties> blades =
        mistuned_blades(sweep.nominal, 4, sample_pattern(sweep.distribution, 4, i));
    fluttering += rotor_stability(blades, sweep.flow, model).least_damped.mode.damping_ratio <= 0.0;
  }
  INFO("tuned flutter at " << stable << " m/s; " << fluttering << " of 24 samples flutter");
  CHECK(fluttering > 0);
  CHECK(fluttering < 24);
  CHECK(outcome.statistics.flutter.count == fluttering);
  CHECK(outcome.statistics.flutter.estimate == fluttering / 24.0);
  CHECK(outcome.statistics.flutter.lower < fluttering / 24.0);
  CHECK(outcome.statistics.flutter.upper > fluttering / 24.0);
}

TEST_CASE("the Wilson interval of 0 and of n successes out of n", "[mistuning]") {
  const double z2 = 1.959963984540054 * 1.959963984540054;
  const Proportion none = wilson_interval(0, 30), all = wilson_interval(30, 30);
  CHECK(none.lower == 0.0);
  CHECK(none.upper == Approx(z2 / (30.0 + z2)).epsilon(1e-14));
  CHECK(all.lower == Approx(30.0 / (30.0 + z2)).epsilon(1e-14));
  CHECK(all.upper == 1.0);
}

TEST_CASE("blades without aerodynamic coupling magnify by their own peaks alone", "[mistuning]") {
  // The isolated-airfoil model at every phase angle: no blade feels another, so the mistuned
  // rotor's largest peak is the largest of its blades' peaks, each solved here as a rotor of one.
  MistuningSweep sweep = frequency_sweep(4, 0.03, 5);
  sweep.distribution.mass_deviation = 0.02;
  sweep.forced = lift_forcing();
  const SweepOutcome outcome = run_sweep(sweep, rotor_model(4, jones_model));
  const RotorAeroModel one_blade = rotor_model(1, jones_model);
  const auto peaks = [&](const BladeProperties& blade) {
    return forced_response({blade}, sweep.flow, one_blade, sweep.forced->forcing,
                           sweep.forced->options)
        .peaks.front();
  };
  const BladePeaks tuned = peaks(sweep.nominal);
  for (const SweepSample& sample : outcome.samples) {
    double h = 0.0, alpha = 0.0;
    for (const BladeProperties& blade :
         mistuned_blades(sweep.nominal, 4, sweep.pattern(sample.index))) {
      const BladePeaks own = peaks(blade);
      h = std::max(h, own.h.amplitude);
      alpha = std::max(alpha, own.alpha.amplitude);
    }
    REQUIRE(sample.magnification);
    CHECK(sample.magnification->h == Approx(h / tuned.h.amplitude).epsilon(1e-9));
    CHECK(sample.magnification->alpha == Approx(alpha / tuned.alpha.amplitude).epsilon(1e-9));
  }
}

TEST_CASE("a vanishing deviation magnifies the forced response by 1", "[mistuning]") {
  MistuningSweep sweep = frequency_sweep(6, 1e-7, 3);
  sweep.forced = lift_forcing();
  const SweepOutcome outcome = run_sweep(sweep, rotor_model(6, synthetic_model));
  CHECK(outcome.statistics.whitehead_bound == (1.0 + std::sqrt(6.0)) / 2.0);
  // The response is continuous in the mistuning: deviations of 1e-7 change it by O(1e-7 / zeta).
  for (const SweepSample& sample : outcome.samples) {
    REQUIRE(sample.magnification);
    CHECK(std::abs(sample.magnification->h - 1.0) < 1e-4);
    CHECK(std::abs(sample.magnification->alpha - 1.0) < 1e-4);
  }
}

TEST_CASE("a sweep that cannot be run is refused naming the field", "[mistuning]") {
  const auto field_of = [](const MistuningSweep& sweep) {
    try {
      validate(sweep);
    } catch (const InputError& error) {
      return error.field();
    }
    return std::string("(accepted)");
  };
  MistuningSweep sweep = frequency_sweep(4, 0.3, 10);
  CHECK(field_of(sweep) == "distribution/standard_deviation/frequency");
  sweep.distribution.frequency_deviation = 0.0;
  sweep.distribution.mass_deviation = -0.01;
  CHECK(field_of(sweep) == "distribution/standard_deviation/mass");
  sweep.distribution.mass_deviation = 0.0;
  sweep.distribution.samples = 0;
  CHECK(field_of(sweep) == "distribution/samples");
  sweep.patterns = {MistuningPattern{}, MistuningPattern{}};
  sweep.patterns[1].torsion_stiffness = {0.0, 0.1, 0.2};
  CHECK(field_of(sweep) == "distribution/patterns/1/torsion_stiffness");
  sweep.patterns[1].torsion_stiffness = {0.0, 0.1, -1.0, 0.0};
  CHECK(field_of(sweep) == "distribution/patterns/1/torsion_stiffness");
  sweep.patterns[1].torsion_stiffness = {0.0, 0.1, -0.5, 0.0};
  CHECK(field_of(sweep) == "(accepted)");
  CHECK(sweep.sample_count() == 2);
  CHECK(sweep.pattern(1) == sweep.patterns[1]);
}
