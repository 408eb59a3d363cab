#include <algorithm>
#include <chrono>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "load_phases.h"

namespace indicial::load {
namespace {

using Clock = std::chrono::steady_clock;

// Jobs still being polled after the phase ends get this long to finish before they count as
// errors.
constexpr std::chrono::seconds kDrainTime{120};

struct JobFigures {
  Tally submissions;         // POST /v1/jobs
  Tally follow_ups;          // GET /v1/jobs/{id}, /result and the conditional /result
  LatencyRecord turnaround;  // from the 202 to the poll that saw the job succeeded
  std::int64_t succeeded = 0;

  void merge(const JobFigures& other) {
    submissions.merge(other.submissions);
    follow_ups.merge(other.follow_ups);
    turnaround.merge(other.turnaround);
    succeeded += other.succeeded;
  }
};

struct PendingJob {
  std::string id;
  Clock::time_point accepted;
};

// One request, sent by send(), counted in `tally` with its latency against `expected`.
template <typename Send>
httplib::Result timed(Tally& tally, int expected, const std::string& what, const Send& send) {
  const Clock::time_point sent = Clock::now();
  httplib::Result result = send();
  tally.count(result, expected, Clock::now() - sent, what);
  return result;
}

bool has_status(const httplib::Result& result, int status) {
  return result && result->status == status;
}

// POSTs a job; its id when accepted (202 with a Location naming it). A 429 is honoured by
// waiting its Retry-After.
std::optional<std::string> submit(httplib::Client& client, const std::string& body, Tally& tally) {
  const httplib::Result result = timed(tally, 202, "POST /v1/jobs", [&] {
    return client.Post("/v1/jobs", body, "application/json");
  });
  if (has_status(result, 202)) {
    const std::string id = nlohmann::json::parse(result->body).value("id", "");
    if (!id.empty() && result->get_header_value("Location") == "/v1/jobs/" + id) return id;
    tally.error("POST /v1/jobs: 202 without an id and its Location");
  } else if (has_status(result, 429)) {
    const int wait_s = std::clamp(std::atoi(result->get_header_value("Retry-After").c_str()), 0, 5);
    std::this_thread::sleep_for(std::chrono::seconds(wait_s));
  }
  return std::nullopt;
}

// Fetches the result of a succeeded job, then again with its ETag, which must answer 304.
void fetch_result(httplib::Client& client, const std::string& id, Tally& tally) {
  const std::string path = "/v1/jobs/" + id + "/result";
  const httplib::Result result =
      timed(tally, 200, "GET /v1/jobs/{id}/result", [&] { return client.Get(path.c_str()); });
  if (!has_status(result, 200)) return;
  const std::string etag = result->get_header_value("ETag");
  if (etag.empty()) {
    tally.error("GET /v1/jobs/{id}/result: no ETag");
    return;
  }
  timed(tally, 304, "GET /v1/jobs/{id}/result If-None-Match", [&] {
    return client.Get(path.c_str(), {{"If-None-Match", etag}});
  });
}

// Polls one job once; true when it has finished (whatever the outcome).
bool poll(httplib::Client& client, const PendingJob& job, JobFigures& figures) {
  const std::string path = "/v1/jobs/" + job.id;
  const httplib::Result result =
      timed(figures.follow_ups, 200, "GET /v1/jobs/{id}", [&] { return client.Get(path.c_str()); });
  if (!has_status(result, 200)) return true;  // an error, counted once
  const nlohmann::json document = nlohmann::json::parse(result->body);
  const std::string status = document.value("status", "");
  if (status == "queued" || status == "running") return false;
  if (status == "succeeded") {
    ++figures.succeeded;
    figures.turnaround.add(Clock::now() - job.accepted);
    fetch_result(client, job.id, figures.follow_ups);
  } else {
    figures.follow_ups.error("job " + status + ": " + document.value("error", std::string()));
  }
  return true;
}

// One connection of the phase: batches of submissions, each polled to its end, until `end`.
void run_job_connection(const PhaseOptions& options, Clock::time_point end, JobFigures& figures) {
  const auto client = connect(options.url);
  while (Clock::now() < end) {
    std::vector<PendingJob> pending;
    for (int i = 0; i < options.batch && Clock::now() < end; ++i) {
      if (auto id = submit(*client, options.body, figures.submissions)) {
        pending.push_back({*id, Clock::now()});
      }
    }
    const Clock::time_point give_up = std::max(end, Clock::now()) + kDrainTime;
    while (!pending.empty() && Clock::now() < give_up) {
      std::this_thread::sleep_for(options.pause);
      std::erase_if(pending, [&](const PendingJob& job) { return poll(*client, job, figures); });
    }
    for (std::size_t i = 0; i < pending.size(); ++i) {
      figures.follow_ups.error("job not finished " + std::to_string(kDrainTime.count()) +
                               " s after the phase");
    }
  }
}

}  // namespace

nlohmann::json run_job_phase(const PhaseOptions& options) {
  const Clock::time_point start = Clock::now();
  const Clock::time_point end = start + options.duration;
  const JobFigures figures = run_concurrently<JobFigures>(
      options.connections,
      [&](int, JobFigures& figures) { run_job_connection(options, end, figures); });
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  Tally all = figures.submissions;
  all.merge(figures.follow_ups);
  nlohmann::json report = all.report("jobs", options.connections, seconds);
  report["batch"] = options.batch;
  report["jobs_accepted"] = figures.submissions.ok;
  report["jobs_succeeded"] = figures.succeeded;
  report["jobs_per_s"] = static_cast<double>(figures.succeeded) / seconds;
  report["submit_latency_ms"] = figures.submissions.latency.summary();
  report["turnaround_ms"] = figures.turnaround.summary();
  return report;
}

}  // namespace indicial::load
