#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "indicial/mistuning_sweep.h"

namespace indicial {
namespace {

// The 97.5 % point of the standard normal distribution.
constexpr double kNormal975 = 1.959963984540054;

// Moments in index order, then the order statistics of the sorted copy (rank q (N - 1),
// interpolated linearly between its neighbours).
SampleDistribution distribution_of(const std::vector<double>& values) {
  const int n = static_cast<int>(values.size());
  SampleDistribution result;
  double sum = 0.0;
  for (double v : values) sum += v;
  result.mean = sum / n;
  double squares = 0.0;
  for (double v : values) squares += (v - result.mean) * (v - result.mean);
  result.standard_deviation = n > 1 ? std::sqrt(squares / (n - 1)) : 0.0;
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  result.min = *low;
  result.max = *high;
  result.min_index = static_cast<int>(low - values.begin());
  result.max_index =
      static_cast<int>(std::find(values.begin(), values.end(), *high) - values.begin());
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  for (double q : kSweepQuantiles) {
    const double rank = q * (n - 1);
    const int below = static_cast<int>(std::floor(rank));
    const int above = std::min(below + 1, n - 1);
    result.quantiles.push_back(sorted[below] + (rank - below) * (sorted[above] - sorted[below]));
  }
  return result;
}

}  // namespace

Proportion wilson_interval(int count, int n) {
  // (p + z^2/2n -+ z sqrt(p (1 - p)/n + z^2/4n^2)) / (1 + z^2/n), p = count / n.
  const double p = static_cast<double>(count) / n;
  const double z2 = kNormal975 * kNormal975;
  const double centre = p + z2 / (2.0 * n);
  const double half = kNormal975 * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  const double denominator = 1.0 + z2 / n;
  // At count 0 (n) the lower (upper) end is 0 (1) exactly, not its rounded difference.
  return {count, p, count == 0 ? 0.0 : (centre - half) / denominator,
          count == n ? 1.0 : (centre + half) / denominator};
}

SweepStatistics sweep_statistics(std::vector<SweepSample> samples, int blades) {
  std::sort(samples.begin(), samples.end(),
            [](const SweepSample& a, const SweepSample& b) { return a.index < b.index; });
  const int n = static_cast<int>(samples.size());
  for (int i = 0; i < n; ++i) {
    if (samples[i].index != i) {
      throw std::invalid_argument("the samples are not exactly 0.." + std::to_string(n - 1) +
                                  ": sample " + std::to_string(i) + " is missing or repeated");
    }
  }
  if (n == 0) throw std::invalid_argument("a sweep needs at least one sample");
  SweepStatistics statistics;
  statistics.samples = n;
  std::vector<double> damping, magnification_h, magnification_alpha;
  int flutter = 0;
  for (const SweepSample& sample : samples) {
    damping.push_back(sample.least_damping_ratio);
    flutter += sample.flutter;
    if (sample.magnification) {
      magnification_h.push_back(sample.magnification->h);
      magnification_alpha.push_back(sample.magnification->alpha);
    }
  }
  statistics.least_damping_ratio = distribution_of(damping);
  statistics.worst_index = statistics.least_damping_ratio.min_index;
  statistics.flutter = wilson_interval(flutter, n);
  if (static_cast<int>(magnification_h.size()) == n) {
    statistics.magnification_h = distribution_of(magnification_h);
    statistics.magnification_alpha = distribution_of(magnification_alpha);
  }
  statistics.whitehead_bound = (1.0 + std::sqrt(static_cast<double>(blades))) / 2.0;
  return statistics;
}

}  // namespace indicial
