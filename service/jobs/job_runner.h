// The job runner: a fixed pool of worker threads, apart from the HTTP threads, that claim
// queued jobs from the store, march them with progress and cancellation, and store the result
// or the reason they failed.
//
// Lifecycle of a job in the store: queued -> running (claimed, attempts + 1) -> succeeded
// (result and ETag stored in the same transaction) | failed (reason) | cancelled (by DELETE).
// A job is cancelled through the store (Store::cancel_job) and then cancel(id) here, which stops
// a running march at its next progress report. On stop() a running march is stopped the same
// way but its job stays 'running' in the store; the next start() (recover_after_restart) puts it
// back in the queue, so that it is re-run, or fails it after max_attempts claims.
//
// When the store cannot take the outcome of a march (StoreUnavailable: disk full, read-only,
// locked), the outcome is kept in memory and written again every poll_interval; meanwhile the
// workers claim no new jobs, so at most one kept outcome per worker waits. A stop() before it is
// written leaves its job 'running' for recovery, which re-runs it.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "store.h"

namespace indicial::service {

struct JobRunnerOptions {
  std::size_t workers = 2;  // threads marching jobs at once
  // How often an idle worker looks for jobs queued by another process; jobs submitted through
  // notify() are claimed at once.
  std::chrono::milliseconds poll_interval{200};
  // Least time between two progress writes of one job to the store.
  std::chrono::milliseconds progress_interval{100};
  int max_attempts = 3;  // claims of one job before a restart fails it instead of re-running it
  // Where failures of the store and startup recovery are reported (nullptr: nowhere); must
  // outlive the runner.
  std::ostream* log = &std::cerr;

  // True if the options can be used; otherwise says in `error` what is wrong.
  bool is_valid(std::string* error) const;
};

// Marches one job request; returns nullopt when `progress` returned false (cancelled).
using JobFunction = std::function<std::optional<nlohmann::json>(const nlohmann::json& request,
                                                                const JobProgress& progress)>;

// Runs one job of a kind other than a march (a sweep), which needs the job itself: its id names
// the state it keeps in the store. Returns nullopt when `progress` returned false (cancelled).
using JobKindFunction =
    std::function<std::optional<nlohmann::json>(const Job& job, const JobProgress& progress)>;

class JobRunner {
 public:
  // Throws std::invalid_argument if `options` are not valid. `store` must outlive the runner.
  // Marches are run by `march`, sweeps by `sweep`; a claimed sweep fails when `sweep` is empty.
  JobRunner(Store& store, JobFunction march, JobRunnerOptions options = {},
            JobKindFunction sweep = {});
  ~JobRunner();  // stops the runner
  JobRunner(const JobRunner&) = delete;
  JobRunner& operator=(const JobRunner&) = delete;

  // Requeues (or fails) jobs a dead process left running, then starts the workers.
  // Throws std::logic_error if already running.
  RecoveryCounts start();
  // Stops claiming, asks running marches to stop (leaving their jobs 'running' for the next
  // start to requeue), and joins the workers. No-op if not running.
  void stop();

  // A job was queued: wakes an idle worker.
  void notify();
  // Stops the march of job `id` if a worker of this runner is running it; true if one was.
  bool cancel(const std::string& id);

  std::size_t running_jobs() const;      // marches in progress in this runner
  std::size_t waiting_outcomes() const;  // finished marches whose outcome awaits the store
  bool is_running() const;

 private:
  // What a worker knows about the job it marches.
  struct Claim {
    std::atomic<bool> cancelled{false};
  };

  // What a march ended with: its result, or why it failed.
  struct Outcome {
    std::string job_id;
    bool succeeded;
    std::string body;  // the result document, or the reason of the failure
  };

  void work();
  std::optional<Outcome> march(const Job& job);  // nullopt when the march was told to stop
  // Writes `outcome` to the store; false when the store cannot take it now.
  bool store_outcome(const Outcome& outcome);
  // Writes the kept outcomes; true when none is left waiting.
  bool store_waiting_outcomes();
  // The progress callback of one march: writes each new phase at once and the progress within
  // a phase at most every progress_interval, with the expected end of the march estimated from
  // its rate so far; says to stop once the job is cancelled here or is no longer running in
  // the store.
  JobProgress progress_reporter(const std::string& id, const Claim& claim);
  // One JSON line on the log, like the access log's.
  void report(const std::string& level, const std::string& message);

  Store& store_;
  JobFunction march_;
  JobKindFunction sweep_;
  JobRunnerOptions options_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::uint64_t submissions_ = 0;  // notify() calls, so that no wake-up is lost
  bool stopping_ = false;
  std::map<std::string, std::shared_ptr<Claim>> claims_;  // by job id
  std::vector<Outcome> waiting_;                          // outcomes the store could not take yet
  std::vector<std::thread> workers_;
  std::mutex log_mutex_;
};

}  // namespace indicial::service
