// The job resource (GET /v1/jobs/{id}), the fields a sweep resource shares with it.
#pragma once

#include <nlohmann/json.hpp>

#include "store.h"

namespace indicial::service {

// id, status, progress, phase, eta_seconds, created, started, finished, error and the links of
// the job under /v1/jobs.
nlohmann::json job_document(const Job& job);

// Queued or running: a client polls it again.
bool is_unfinished(JobStatus status);

}  // namespace indicial::service
