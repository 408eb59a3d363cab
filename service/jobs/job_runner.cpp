#include "job_runner.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>

#include "digests.h"
#include "json_text.h"
#include "utc_time.h"

namespace indicial::service {

bool JobRunnerOptions::is_valid(std::string* error) const {
  const auto fail = [&](const std::string& message) {
    if (error != nullptr) *error = message;
    return false;
  };
  if (workers < 1) return fail("workers must be at least 1");
  if (poll_interval.count() < 1) return fail("poll_interval must be at least 1 ms");
  if (progress_interval.count() < 0) return fail("progress_interval must not be negative");
  if (max_attempts < 1) return fail("max_attempts must be at least 1");
  return true;
}

JobRunner::JobRunner(Store& store, JobFunction march, JobRunnerOptions options,
                     JobKindFunction sweep)
    : store_(store), march_(std::move(march)), sweep_(std::move(sweep)), options_(options) {
  std::string error;
  if (!options_.is_valid(&error)) throw std::invalid_argument("job runner options: " + error);
}

JobRunner::~JobRunner() { stop(); }

RecoveryCounts JobRunner::start() {
  std::lock_guard lock(mutex_);
  if (!workers_.empty()) throw std::logic_error("the job runner is already running");
  const RecoveryCounts recovered = store_.recover_after_restart(options_.max_attempts);
  if (recovered.requeued > 0 || recovered.failed > 0) {
    report("info",
           "jobs left running by a previous process: " + std::to_string(recovered.requeued) +
               " queued again, " + std::to_string(recovered.failed) + " failed");
  }
  stopping_ = false;
  for (std::size_t i = 0; i < options_.workers; ++i) workers_.emplace_back([this] { work(); });
  return recovered;
}

void JobRunner::stop() {
  std::vector<std::thread> workers;
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    for (auto& [id, claim] : claims_) claim->cancelled = true;
    workers.swap(workers_);
  }
  wake_.notify_all();
  for (std::thread& worker : workers) worker.join();
  std::lock_guard lock(mutex_);
  for (const Outcome& outcome : waiting_) {
    report("error", "job " + outcome.job_id +
                        " stays running: its outcome could not be stored before the stop; the "
                        "next start runs it again");
  }
  waiting_.clear();
}

void JobRunner::notify() {
  {
    std::lock_guard lock(mutex_);
    ++submissions_;
  }
  wake_.notify_one();
}

bool JobRunner::cancel(const std::string& id) {
  std::lock_guard lock(mutex_);
  const auto it = claims_.find(id);
  if (it == claims_.end()) return false;
  it->second->cancelled = true;
  return true;
}

std::size_t JobRunner::running_jobs() const {
  std::lock_guard lock(mutex_);
  return claims_.size();
}

bool JobRunner::is_running() const {
  std::lock_guard lock(mutex_);
  return !workers_.empty();
}

std::size_t JobRunner::waiting_outcomes() const {
  std::lock_guard lock(mutex_);
  return waiting_.size();
}

void JobRunner::work() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    const std::uint64_t seen = submissions_;
    lock.unlock();
    std::optional<Job> job;
    if (store_waiting_outcomes()) {
      try {
        job = store_.claim_next_queued();
      } catch (const std::exception& error) {
        report("error", std::string("cannot claim a queued job: ") + error.what());
      }
    }
    if (job) {
      std::optional<Outcome> outcome = march(*job);
      if (outcome && !store_outcome(*outcome)) {
        std::lock_guard keep(mutex_);
        waiting_.push_back(std::move(*outcome));
      }
    }
    lock.lock();
    if (!job) {
      wake_.wait_for(lock, options_.poll_interval,
                     [&] { return stopping_ || submissions_ != seen; });
    }
  }
}

std::optional<JobRunner::Outcome> JobRunner::march(const Job& job) {
  const auto claim = std::make_shared<Claim>();
  {
    std::lock_guard lock(mutex_);
    claim->cancelled = stopping_;
    claims_[job.id] = claim;
  }
  std::optional<Outcome> outcome;
  try {
    const JobProgress progress = progress_reporter(job.id, *claim);
    if (job.kind == JobKind::kSweep && !sweep_) {
      throw std::runtime_error("this service runs no sweeps");
    }
    const std::optional<nlohmann::json> result =
        job.kind == JobKind::kSweep ? sweep_(job, progress)
                                    : march_(nlohmann::json::parse(job.request), progress);
    if (result && progress(JobPhase::kStoring, 1.0)) {
      outcome = Outcome{job.id, true, json_text(*result)};
    }
  } catch (const std::exception& error) {
    outcome = Outcome{job.id, false, error.what()};
  }
  std::lock_guard lock(mutex_);
  claims_.erase(job.id);
  return outcome;
}

bool JobRunner::store_outcome(const Outcome& outcome) {
  try {
    if (outcome.succeeded) {
      store_.finish_job(outcome.job_id, outcome.body, strong_etag(outcome.body));
    } else {
      store_.fail_job(outcome.job_id, outcome.body);
    }
    return true;
  } catch (const StoreUnavailable& error) {
    report("error", "cannot store the outcome of job " + outcome.job_id +
                        " now; it is kept and written again later: " + error.what());
    return false;
  } catch (const std::exception& error) {
    report("error", "cannot store the outcome of job " + outcome.job_id + ": " + error.what());
    return true;
  }
}

bool JobRunner::store_waiting_outcomes() {
  std::vector<Outcome> outcomes;
  {
    std::lock_guard lock(mutex_);
    outcomes.swap(waiting_);
  }
  std::vector<Outcome> still_waiting;
  for (Outcome& outcome : outcomes) {
    if (!store_outcome(outcome)) still_waiting.push_back(std::move(outcome));
  }
  std::lock_guard lock(mutex_);
  waiting_.insert(waiting_.end(), std::make_move_iterator(still_waiting.begin()),
                  std::make_move_iterator(still_waiting.end()));
  return waiting_.empty();
}

JobProgress JobRunner::progress_reporter(const std::string& id, const Claim& claim) {
  using Clock = std::chrono::steady_clock;
  struct Reported {
    std::optional<JobPhase> phase;
    Clock::time_point written;
    Clock::time_point march_start;
  };
  // The first report is written at once, which also notices a cancellation that came between
  // the claim and the start of the march.
  auto reported = std::make_shared<Reported>();
  return [this, id, &claim, reported](JobPhase phase, double progress) {
    if (claim.cancelled) return false;
    const Clock::time_point now = Clock::now();
    const bool new_phase = reported->phase != phase;
    if (std::isnan(progress) ||
        (!new_phase && now - reported->written < options_.progress_interval)) {
      return true;
    }
    if (new_phase && phase == JobPhase::kMarching) reported->march_start = now;
    reported->phase = phase;
    reported->written = now;
    progress = std::clamp(progress, 0.0, 1.0);
    std::optional<double> expected_finish;
    if (phase == JobPhase::kMarching && progress > 0.0) {
      // The rest of the march at the rate of its part done so far.
      const std::chrono::duration<double> elapsed = now - reported->march_start;
      expected_finish = unix_seconds(std::chrono::system_clock::now()) +
                        elapsed.count() * (1.0 - progress) / progress;
    }
    try {
      return store_.update_progress(id, phase, progress, expected_finish);
    } catch (const std::exception& error) {
      report("error", "cannot record the progress of job " + id + ": " + error.what());
      return true;
    }
  };
}

void JobRunner::report(const std::string& level, const std::string& message) {
  if (options_.log == nullptr) return;
  const nlohmann::json line = {{"time", rfc3339_utc(std::chrono::system_clock::now())},
                               {"level", level},
                               {"component", "job_runner"},
                               {"message", message}};
  std::lock_guard lock(log_mutex_);
  *options_.log << line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  options_.log->flush();
}

}  // namespace indicial::service
