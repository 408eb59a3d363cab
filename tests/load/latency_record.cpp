#include "latency_record.h"

#include <algorithm>
#include <cmath>

namespace indicial::load {

void LatencyRecord::add(std::chrono::steady_clock::duration latency) {
  samples_ms_.push_back(std::chrono::duration<double, std::milli>(latency).count());
  sorted_ = false;
}

void LatencyRecord::merge(const LatencyRecord& other) {
  samples_ms_.insert(samples_ms_.end(), other.samples_ms_.begin(), other.samples_ms_.end());
  sorted_ = false;
}

// Nearest rank: the smallest sample with at least ceil(q n) samples at or below it.
double LatencyRecord::quantile_ms(double q) const {
  if (samples_ms_.empty()) return 0.0;
  if (!sorted_) {
    std::sort(samples_ms_.begin(), samples_ms_.end());
    sorted_ = true;
  }
  const auto n = static_cast<double>(samples_ms_.size());
  const auto rank = static_cast<std::size_t>(std::max(1.0, std::ceil(q * n)));
  return samples_ms_[std::min(rank, samples_ms_.size()) - 1];
}

nlohmann::json LatencyRecord::summary() const {
  const auto rounded = [](double ms) { return std::round(ms * 1000.0) / 1000.0; };
  return {{"p50", rounded(quantile_ms(0.50))},
          {"p90", rounded(quantile_ms(0.90))},
          {"p99", rounded(quantile_ms(0.99))},
          {"max", rounded(quantile_ms(1.0))}};
}

}  // namespace indicial::load
