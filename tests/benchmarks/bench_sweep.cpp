// Cost of a mistuning sweep's stability analyses: a B = 24 rotor of the reference blade (fit 2
// poles per coefficient), frequencies mistuned with sigma = 2 %, each sample the least-damped
// mode of the dense eigen-solve of the whole mistuned rotor. 100 seeded samples (a 1000-sample
// sweep is ten times as long: the samples cost the same), median CPU time of 3 sweeps, per
// sample, and the statistics (not a test).
#include <cstdio>

#include "cpu_time.h"
#include "indicial/cascade_fit.h"
#include "indicial/mistuning_sweep.h"

using namespace indicial;

int main() {
  const int blades = 24, samples = 100;
  const Cascade cascade{30.0 * kPi / 180.0, 1.0, 0.5};
  CascadeFitOptions settings;
  settings.rational.poles = 2;
  const RotorAeroModel model = fit_rotor(cascade, blades, settings);
  MistuningSweep sweep;
  sweep.nominal = {0.8640, 0.000462, 0.0, 394600.0, 211.0};
  sweep.blades = blades;
  sweep.flow = {1.225, 75.0, 0.10};
  sweep.distribution.seed = 2026;
  sweep.distribution.samples = samples;
  sweep.distribution.frequency_deviation = 0.02;
  SweepOutcome outcome;
  const double seconds = median_cpu_seconds(3, [&] { outcome = run_sweep(sweep, model); });
  const SweepStatistics& s = outcome.statistics;
  std::printf("B = %d, %d samples: %.2f s CPU (median of 3), %.2f ms per sample\n", blades, samples,
              seconds, 1e3 * seconds / samples);
  std::printf(
      "tuned least damping ratio %.6g; mistuned mean %.6g, std %.3g, min %.6g (sample "
      "%d), max %.6g; flutter %d of %d [%.4f, %.4f]\n",
      outcome.tuned.stability.least_damped.mode.damping_ratio, s.least_damping_ratio.mean,
      s.least_damping_ratio.standard_deviation, s.least_damping_ratio.min, s.worst_index,
      s.least_damping_ratio.max, s.flutter.count, s.samples, s.flutter.lower, s.flutter.upper);
}
