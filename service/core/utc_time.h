// Timestamps as the API and the store write them: RFC 3339 UTC with milliseconds,
// e.g. 2026-01-31T12:00:00.000Z.
#pragma once

#include <chrono>
#include <string>

namespace indicial::service {

std::string rfc3339_utc(std::chrono::system_clock::time_point time);

// rfc3339_utc of the current time.
std::string utc_now();

// Seconds since the Unix epoch, as the store keeps times it computes with.
double unix_seconds(std::chrono::system_clock::time_point time);

}  // namespace indicial::service
