// Latency samples of one load phase and their order statistics.
#pragma once

#include <chrono>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <vector>

namespace indicial::load {

class LatencyRecord {
 public:
  void add(std::chrono::steady_clock::duration latency);
  void merge(const LatencyRecord& other);
  std::size_t count() const { return samples_ms_.size(); }
  // The q-quantile (0 <= q <= 1) in ms by the nearest-rank rule; 0 when empty.
  double quantile_ms(double q) const;
  // {"p50", "p90", "p99", "max"} in ms.
  nlohmann::json summary() const;

 private:
  mutable std::vector<double> samples_ms_;
  mutable bool sorted_ = true;
};

}  // namespace indicial::load
