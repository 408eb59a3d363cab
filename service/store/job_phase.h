// What a running job is doing, as its progress reports tell the store and clients see it.
#pragma once

#include <functional>
#include <optional>
#include <string_view>

namespace indicial::service {

// The phases of a job, in the order a job passes them.
enum class JobPhase { kFitting, kMarching, kChecking, kStoring };

std::string_view to_string(JobPhase phase);  // "fitting", "marching", "checking", "storing"
std::optional<JobPhase> parse_job_phase(std::string_view text);

// Told the phase a job is in and the fraction of its march done (0..1); returns false to stop.
using JobProgress = std::function<bool(JobPhase phase, double progress)>;

}  // namespace indicial::service
