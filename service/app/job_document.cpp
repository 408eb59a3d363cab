#include "job_document.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "utc_time.h"

namespace indicial::service {
namespace {

using Json = nlohmann::json;

Json optional_text(const std::optional<std::string>& text) {
  return text ? Json(*text) : Json(nullptr);
}

// Seconds until a running march is expected to end, never negative; null when not estimated.
Json eta_seconds(const Job& job) {
  if (!job.expected_finish) return nullptr;
  const double now = unix_seconds(std::chrono::system_clock::now());
  return std::max(0.0, std::round((*job.expected_finish - now) * 10.0) / 10.0);
}

}  // namespace

Json job_document(const Job& job) {
  const std::string self = "/v1/jobs/" + job.id;
  return {{"id", job.id},
          {"status", to_string(job.status)},
          {"progress", job.progress},
          {"phase", job.phase ? Json(to_string(*job.phase)) : Json(nullptr)},
          {"eta_seconds", eta_seconds(job)},
          {"created", job.created},
          {"started", optional_text(job.started)},
          {"finished", optional_text(job.finished)},
          {"error", optional_text(job.error)},
          {"links", {{"self", self}, {"result", self + "/result"}, {"plot", self + "/plot.svg"}}}};
}

bool is_unfinished(JobStatus status) {
  return status == JobStatus::kQueued || status == JobStatus::kRunning;
}

}  // namespace indicial::service
