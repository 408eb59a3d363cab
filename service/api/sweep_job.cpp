#include "sweep_job.h"

#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "input_errors.h"
#include "json_text.h"
#include "mistuning_sweep_request.h"

namespace indicial::service {
namespace {

using Clock = std::chrono::steady_clock;

// The stored records of the sweep, as samples, in index order.
std::vector<SweepSample> stored_samples(const Store& store, const std::string& job_id) {
  std::vector<SweepSample> samples;
  for (const auto& stored : store.sweep_samples(job_id)) {
    samples.push_back(sample_from_json(nlohmann::json::parse(stored.second)));
  }
  return samples;
}

// The records of finished samples on their way to the store.
class SampleBatch {
 public:
  SampleBatch(Store& store, std::string job_id) : store_(store), job_id_(std::move(job_id)) {}

  void add(const SweepSample& sample) {
    pending_.emplace_back(sample.index, json_text(sample_json(sample)));
  }
  // Stores the pending records once kSweepBatchSeconds have passed since the last store, or at
  // once when `now`; false when the job is no longer running. A store that cannot take the
  // batch now keeps it for the next call.
  bool flush(bool now) {
    if (pending_.empty() || (!now && Clock::now() - stored_ < kBatchInterval)) return true;
    try {
      if (!store_.store_sweep_samples(job_id_, pending_)) return false;
    } catch (const StoreUnavailable&) {
      return true;
    }
    pending_.clear();
    stored_ = Clock::now();
    return true;
  }

 private:
  static constexpr std::chrono::duration<double> kBatchInterval{kSweepBatchSeconds};
  Store& store_;
  std::string job_id_;
  std::vector<std::pair<int, std::string>> pending_;
  Clock::time_point stored_ = Clock::now();
};

}  // namespace

void check_sweep_request(const nlohmann::json& body, const Limits& limits, const Store* store) {
  answering_input_errors(
      [&] { check_rotor_source(read_mistuning_sweep_request(body, limits).rotor, store); });
}

std::optional<nlohmann::json> run_sweep_job(const Job& job, Store& store, const Limits& limits,
                                            const JobProgress& progress) {
  return answering_input_errors([&]() -> std::optional<nlohmann::json> {
    const MistuningSweepRequest request =
        read_mistuning_sweep_request(nlohmann::json::parse(job.request), limits);
    if (!progress(JobPhase::kFitting, 0.0)) return std::nullopt;
    const RotorRequest rotor = resolve_rotor(request.rotor, &store);
    const TunedReference tuned = tuned_reference(request.sweep, rotor.aerodynamics);
    const nlohmann::json tuned_document = tuned_json(tuned);
    const nlohmann::json reference = {{"tuned", tuned_document}, {"warnings", rotor.warnings}};
    if (!store.store_sweep_reference(job.id, json_text(reference))) return std::nullopt;

    const int count = request.sweep.sample_count();
    std::vector<SweepSample> samples = stored_samples(store, job.id);
    std::vector<bool> done(static_cast<std::size_t>(count), false);
    for (const SweepSample& sample : samples)
      done.at(static_cast<std::size_t>(sample.index)) = true;
    SampleBatch batch(store, job.id);
    for (int i = 0; i < count; ++i) {
      if (done[static_cast<std::size_t>(i)]) continue;
      if (!progress(JobPhase::kMarching, static_cast<double>(samples.size()) / count)) {
        batch.flush(true);
        return std::nullopt;
      }
      samples.push_back(run_sample(request.sweep, rotor.aerodynamics, tuned, i));
      batch.add(samples.back());
      if (!batch.flush(false)) return std::nullopt;
    }
    if (!batch.flush(true)) return std::nullopt;
    const SweepStatistics statistics = sweep_statistics(std::move(samples), request.sweep.blades);
    return sweep_statistics_json(request.sweep, tuned_document, statistics, rotor.warnings);
  });
}

SweepState sweep_state(const Job& job, const Store& store, const Limits& limits,
                       bool with_statistics) {
  const MistuningSweepRequest request =
      read_mistuning_sweep_request(nlohmann::json::parse(job.request), limits);
  SweepState state;
  state.samples = request.sweep.sample_count();
  if (!with_statistics) {
    state.samples_done = static_cast<int>(store.count_sweep_samples(job.id));
    return state;
  }
  std::vector<SweepSample> samples = stored_samples(store, job.id);
  state.samples_done = static_cast<int>(samples.size());
  std::size_t prefix = 0;
  while (prefix < samples.size() && samples[prefix].index == static_cast<int>(prefix)) ++prefix;
  samples.resize(prefix);
  const std::optional<std::string> reference = store.sweep_reference(job.id);
  if (samples.empty() || !reference) return state;
  const nlohmann::json stored = nlohmann::json::parse(*reference);
  const SweepStatistics statistics = sweep_statistics(std::move(samples), request.sweep.blades);
  state.statistics =
      sweep_statistics_json(request.sweep, stored.at("tuned"), statistics, stored.at("warnings"));
  return state;
}

}  // namespace indicial::service
