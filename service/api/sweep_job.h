// A mistuning sweep run as a durable job (POST /v1/sweeps): the same request and statistics
// document as the in-process sweep (mistuning_sweep_document), with every sample's record kept in
// the store as it is done, so that a sweep interrupted by a restart resumes where it stopped and
// a running or cancelled sweep shows the statistics of its samples so far.
//
// Samples are computed in index order and stored in batches (at least every
// kSweepBatchSeconds, and whenever the sweep stops), so the stored samples are always a prefix
// 0..k-1 of the sweep; the statistics of a prefix are sweep_statistics over those k records, the
// document of a sweep of k samples. The final statistics reduce the stored records (which
// round-trip exactly) and the ones computed since, in index order: the same bytes as the sweep
// run at once, however often it was interrupted.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "job_phase.h"
#include "service_limits.h"
#include "store.h"

namespace indicial::service {

// The longest time the records of finished samples wait in memory before they are stored.
inline constexpr double kSweepBatchSeconds = 1.0;

// The checks of a sweep request that compute nothing (as the in-process sweep reads it, and the
// stored fit of fit_id exists and is of this rotor); throws RequestError.
void check_sweep_request(const nlohmann::json& body, const Limits& limits, const Store* store);

// Runs the sweep job `job`: resolves its rotor (phase fitting), stores its reference, computes
// the samples the store does not hold yet (phase marching, progress = samples done / samples)
// and returns the statistics document of every sample; nullopt when `progress` says to stop or
// the job is no longer running in the store. A bad request throws RequestError.
std::optional<nlohmann::json> run_sweep_job(const Job& job, Store& store, const Limits& limits,
                                            const JobProgress& progress);

// What a sweep job shows while it lives.
struct SweepState {
  int samples = 0;       // of the whole sweep
  int samples_done = 0;  // stored
  // The statistics document of the stored prefix of samples; null when none is stored.
  nlohmann::json statistics;
};
// The sweep's state from the store; statistics are reduced only when `with_statistics`.
SweepState sweep_state(const Job& job, const Store& store, const Limits& limits,
                       bool with_statistics);

}  // namespace indicial::service
