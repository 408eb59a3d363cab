// Cost of a mistuning sweep's stability analyses: a B = 24 rotor of the reference blade (fit 2
// poles per coefficient), frequencies mistuned with sigma = 2 %, each sample the least-damped
// mode of the dense eigen-solve of the whole mistuned rotor. 100 seeded samples, each timed
// alone (thread CPU time): prints the median and the range per sample, the sweep's total and the
// statistics (not a test). A 1000-sample sweep costs ten times as much: every sample is alike.
#include <algorithm>
#include <cstdio>
#include <vector>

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
  const TunedReference tuned = tuned_reference(sweep, model);
  std::vector<SweepSample> records;
  std::vector<double> milliseconds;
  for (int i = 0; i < samples; ++i) {
    const double start = thread_cpu_milliseconds();
    records.push_back(run_sample(sweep, model, tuned, i));
    milliseconds.push_back(thread_cpu_milliseconds() - start);
  }
  double total = 0.0;
  for (double ms : milliseconds) total += ms;
  std::sort(milliseconds.begin(), milliseconds.end());
  const SweepStatistics s = sweep_statistics(records, blades);
  std::printf("B = %d, %d samples: %.1f ms CPU per sample (median; %.1f..%.1f), %.1f s in all\n",
              blades, samples, milliseconds[samples / 2], milliseconds.front(), milliseconds.back(),
              1e-3 * total);
  std::printf(
      "tuned least damping ratio %.6g; mistuned mean %.6g, std %.3g, min %.6g (sample %d), "
      "max %.6g; flutter %d of %d [%.4f, %.4f]\n",
      tuned.stability.least_damped.mode.damping_ratio, s.least_damping_ratio.mean,
      s.least_damping_ratio.standard_deviation, s.least_damping_ratio.min, s.worst_index,
      s.least_damping_ratio.max, s.flutter.count, s.samples, s.flutter.lower, s.flutter.upper);
}
